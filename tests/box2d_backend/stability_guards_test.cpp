// The Box2D guards the stability map asked for (docs/stability.md): a step above 25 us, or a
// restitution threshold below the micro-bounce bound, is refused naming the field and the allowed
// range, unless the scene allows unstable settings; a contact
// penetration beyond box2d.max_overlap_fraction stops the run as a numerical failure.

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "box2d_backend/box2d_plan.h"
#include "scene/scene_json.h"
#include "support/test_support.h"
#include "util/spec_error.h"

namespace shaker {
namespace {

nlohmann::json small_bed() {
  nlohmann::json spec = test::read_json(test::source_dir() / "experiments" / "stability.json")["base"];
  spec["backend"] = "box2d";
  spec["container"] = {{"width_over_d", 8}, {"wall_height_over_d", 40}};
  spec["particles"]["bed_depth_over_d"] = 3;
  return spec;
}

TEST(Box2DStepGuard, RefusesAStepAbove25MicrosecondsNamingStepsPerCycle) {
  nlohmann::json spec = small_bed();
  spec["box2d"] = {{"steps_per_cycle", 1000}};  // 50 us at 20 Hz
  Scene s = parse_scene(spec);
  const auto e = test::spec_error_of([&] { box2d::plan_box2d(s); });
  ASSERT_TRUE(e) << "not refused";
  EXPECT_EQ(e->path(), "/box2d/steps_per_cycle");
  EXPECT_NE(std::string(e->what()).find("steps_per_cycle >= 2000"), std::string::npos) << e->what();
  s.allow_unstable = true;
  EXPECT_NO_THROW(box2d::plan_box2d(s));
}

TEST(Box2DStepGuard, TheDefaultStepIsAccepted) {
  Scene s = parse_scene(small_bed());
  EXPECT_NO_THROW(box2d::plan_box2d(s));
}

TEST(Box2DThresholdGuard, AThresholdBelowTheMicroBounceBoundIsRefusedNamingTheBound) {
  nlohmann::json spec = small_bed();
  for (const char* pair : {"particle_particle", "particle_wall"}) {
    spec["materials"][pair].erase("nu_n");
    spec["materials"][pair]["restitution"] = 0.98;
  }
  spec["box2d"] = {{"restitution_threshold", 0.0}};
  Scene s = parse_scene(spec);
  const auto e = test::spec_error_of([&] { box2d::plan_box2d(s); });
  ASSERT_TRUE(e) << "not refused";
  EXPECT_EQ(e->path(), "/box2d/restitution_threshold");
  // g dt / (1 - e) at 2000 steps per cycle, 20 Hz: 9.81 * 2.5e-5 / 0.02 = 0.0123 m/s
  EXPECT_NE(std::string(e->what()).find("allowed: restitution_threshold >= 0.0122"), std::string::npos) << e->what();
  s.allow_unstable = true;
  EXPECT_NO_THROW(box2d::plan_box2d(s));
  spec["box2d"] = {{"restitution_threshold", 0.02}};  // above the bound: accepted
  EXPECT_NO_THROW(box2d::plan_box2d(parse_scene(spec)));
}

TEST(Box2DOverlapGuard, APenetrationAboveTheLimitStopsTheRun) {
  // A resting bed penetrates by Box2D's slop (~0.5 % of d at 1 mm per unit): a limit of 1e-4 must fire.
  nlohmann::json spec = small_bed();
  spec["box2d"] = {{"max_overlap_fraction", 1e-4}, {"overlap_check_interval", 1}};
  Scene s = parse_scene(spec);
  auto b = find_backend("box2d", "backend").create(s, 1);
  long k = 0;
  for (; k < 4000 && !b->failure(); ++k) b->step();
  ASSERT_NE(b->failure(), nullptr) << "no failure after " << k << " steps";
  EXPECT_EQ(b->failure()->kind, "overlap");
  EXPECT_GT(b->failure()->value, 1e-4);
}

TEST(Box2DOverlapGuard, TheDefaultLimitDoesNotFireOnASettlingBed) {
  Scene s = parse_scene(small_bed());
  auto b = find_backend("box2d", "backend").create(s, 1);
  for (long k = 0; k < 4000 && !b->failure(); ++k) b->step();
  EXPECT_EQ(b->failure(), nullptr) << b->failure()->message;
}

}  // namespace
}  // namespace shaker
