// The backend table answers what callers would otherwise decide by a backend's name: the checks
// before a run, the time-step knob, the half step, the accuracy knob of a work-precision run.

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"
#include "support/test_support.h"
#include "util/spec_error.h"

namespace shaker {
namespace {

using nlohmann::json;

TEST(BackendTable, AnUnknownNameListsTheRowsAndSuggestsTheNearest) {
  const auto e = test::spec_error_of([] { (void)find_backend("box2", "/backend"); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->path(), "/backend");
  EXPECT_NE(std::string(e->what()).find("did you mean \"box2d\""), std::string::npos) << e->what();
  EXPECT_NE(std::string(e->what()).find("allowed: native, box2d"), std::string::npos) << e->what();
}

TEST(BackendTable, OnlyBox2DIsRigid) {
  EXPECT_FALSE(find_backend("native", "").rigid);
  EXPECT_TRUE(find_backend("box2d", "").rigid);
}

TEST(BackendTable, CheckSceneRefusesAStepAboveEachBackendsBound) {
  // Native: dt above the stable bound of the contact law; Box2D: too few steps per cycle.
  json spec = test::small_shaken_bed(20, 10);
  spec["time_step"] = {{"fraction_of_contact_time", 2.0}};
  EXPECT_TRUE(test::spec_error_of([&] { find_backend("native", "").check_scene(parse_scene(spec)); }));
  spec["time_step"] = {{"fraction_of_contact_time", 0.1}};
  EXPECT_FALSE(test::spec_error_of([&] { find_backend("native", "").check_scene(parse_scene(spec)); }));
  spec["box2d"] = {{"steps_per_cycle", 10}};
  spec["backend"] = "box2d";
  EXPECT_TRUE(test::spec_error_of([&] { find_backend("box2d", "").check_scene(parse_scene(spec)); }));
}

TEST(BackendTable, TheTimeStepKnobIsEachBackendsOwnField) {
  json n, b;
  find_backend("native", "").set_time_step_fraction(n, 0.05, 3.5e-5);
  find_backend("box2d", "").set_time_step_fraction(b, 0.05, 3.5e-5);
  EXPECT_DOUBLE_EQ(n["time_step"]["fraction_of_contact_time"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(b["box2d"]["static_dt"].get<double>(), 0.05 * 3.5e-5);
}

TEST(BackendTable, AccuracySettingPutsTheStepLadderInOrderAndNamesOtherKnobs) {
  const BackendEntry& native = find_backend("native", "");
  const BackendEntry& box2d = find_backend("box2d", "");
  const AccuracySetting coarse = native.accuracy_setting({{"time_step", {{"fraction_of_contact_time", 0.2}}}}, "paper_linear", 714);
  const AccuracySetting fine = native.accuracy_setting({{"time_step", {{"fraction_of_contact_time", 0.01}}}}, "paper_linear", 14270);
  EXPECT_TRUE(coarse.ladder && fine.ladder);
  EXPECT_GT(fine.fineness, coarse.fineness);
  EXPECT_EQ(coarse.value, "t_c/5");
  const AccuracySetting model = native.accuracy_setting(json::object(), "hertz_mindlin", 1427);
  EXPECT_FALSE(model.ladder);
  EXPECT_EQ(model.knob, "contact model");

  const AccuracySetting spc = box2d.accuracy_setting({{"box2d", {{"steps_per_cycle", 4000}}}}, "box2d_rigid_impulse", 4000);
  EXPECT_TRUE(spc.ladder);
  EXPECT_DOUBLE_EQ(spc.fineness, 4000);
  const AccuracySetting it = box2d.accuracy_setting({{"box2d", {{"velocity_iterations", 4}, {"position_iterations", 2}}}},
                                                    "box2d_rigid_impulse", 2000);
  EXPECT_FALSE(it.ladder);
  EXPECT_EQ(it.short_label, "it 4/2");
}

}  // namespace
}  // namespace shaker
