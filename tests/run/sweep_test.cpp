// Sweep expansion (src/run/sweep.cpp): the order and ids of points, zipped cases, ranges, and the
// --backend switch, which selects on a multi-backend sweep and overrides on a single-backend one.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "run/sweep.h"
#include "support/test_support.h"
#include "util/spec_error.h"

namespace shaker {
namespace {

using nlohmann::json;

json base() { return json{{"seed", 1}, {"backend", "native"}, {"vibration", {{"frequency", 20}}}}; }

TEST(Sweep, LastAxisVariesFastestAndIdsNameTheValues) {
  json s = base();
  s["sweep"] = {{"vibration.amplitude_over_d", {0.5, 1.0}}};
  s["seeds"] = {1, 2};
  auto p = expand_sweep(s, "");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].id, "000_amplitude_over_d=0.5_s1");
  EXPECT_EQ(p[1].id, "001_amplitude_over_d=0.5_s2");
  EXPECT_EQ(p[3].id, "003_amplitude_over_d=1_s2");
  EXPECT_EQ(p[3].spec["vibration"]["amplitude_over_d"], 1.0);
  EXPECT_EQ(p[3].spec["seed"], 2);
  EXPECT_FALSE(p[0].spec.contains("sweep"));
  EXPECT_FALSE(p[0].spec.contains("seeds"));
}

TEST(Sweep, RangeAxisIncludesBothEnds) {
  json s = base();
  s["sweep"] = {{"container.width_over_d", {{"from", 50}, {"to", 100}, {"step", 25}}}};
  auto p = expand_sweep(s, "");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[2].spec["container"]["width_over_d"], 100.0);
}

TEST(Sweep, CaseAxesAreZippedAndTwoCaseAxesMultiply) {
  json s = base();
  s["sweep"] = {{"cases_a", json::array({json{{"container.width_over_d", 50}, {"particles.bed_depth_over_d", 10}},
                                         json{{"container.width_over_d", 100}, {"particles.bed_depth_over_d", 20}}})},
                {"cases_b", json::array({json{{"contact_model", "paper_linear"}}, json{{"backend", "box2d"}}})}};
  auto p = expand_sweep(s, "");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[2].spec["container"]["width_over_d"], 100);
  EXPECT_EQ(p[2].spec["particles"]["bed_depth_over_d"], 20);
  EXPECT_EQ(p[3].spec["backend"], "box2d");
}

TEST(Sweep, BackendSwitchSelectsWhenCasesVaryTheBackend) {
  json s = base();
  s["sweep"] = {{"cases", json::array({json{{"contact_model", "paper_linear"}}, json{{"contact_model", "frictionless"}},
                                       json{{"backend", "box2d"}}})}};
  s["seeds"] = {1, 2};
  auto all = expand_sweep(s, "");
  auto b2 = expand_sweep(s, "box2d");
  ASSERT_EQ(b2.size(), 2u);
  // The ids are those of the full sweep: a backend's points land in the same directories.
  EXPECT_EQ(b2[0].id, all[4].id);
  EXPECT_EQ(b2[1].id, all[5].id);
  auto nat = expand_sweep(s, "native");
  ASSERT_EQ(nat.size(), 4u);
  for (const auto& q : nat) EXPECT_EQ(q.spec["backend"], "native");
}

TEST(Sweep, BackendSwitchSelectsFromABackendsList) {
  json s = base();
  s["backends"] = {"native", "box2d"};
  auto p = expand_sweep(s, "box2d");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].spec["backend"], "box2d");
}

TEST(Sweep, BackendSwitchOverridesASingleBackendSweep) {
  json s = base();
  s["seeds"] = {1, 2, 3};
  auto p = expand_sweep(s, "box2d");
  ASSERT_EQ(p.size(), 3u);
  for (const auto& q : p) EXPECT_EQ(q.spec["backend"], "box2d");
}

TEST(Sweep, IdsAreUnique) {
  json s = base();
  s["sweep"] = {{"vibration.amplitude_over_d", {0.5, 1.0, 1.5}}, {"materials.particle_wall.mu", {0.0, 1.0}}};
  s["contact_models"] = {"paper_linear", "hertz_mindlin"};
  auto p = expand_sweep(s, "");
  std::set<std::string> ids;
  for (const auto& q : p) ids.insert(q.id);
  EXPECT_EQ(ids.size(), p.size());
  EXPECT_EQ(p.size(), 12u);
}

TEST(Sweep, EmptyAxisAndBadRangeNameTheField) {
  json s = base();
  s["sweep"] = {{"vibration.amplitude_over_d", json::array()}};
  const auto e = test::spec_error_of([&] { expand_sweep(s, ""); });
  ASSERT_TRUE(e) << "empty axis accepted";
  EXPECT_NE(std::string(e->what()).find("amplitude_over_d"), std::string::npos) << e->what();
  s["sweep"] = {{"vibration.amplitude_over_d", {{"from", 1}, {"to", 0}, {"step", 0.5}}}};
  EXPECT_THROW(expand_sweep(s, ""), SpecError);
}


TEST(Sweep, RangeWithATinyStepNamesTheAxisAndTheValueLimit) {
  json s = base();
  s["sweep"] = {{"vibration.gamma", {{"from", 1}, {"to", 2}, {"step", 1e-300}}}};
  const auto e = test::spec_error_of([&] { expand_sweep(s, ""); });
  ASSERT_TRUE(e) << "a range of 1e300 values accepted";
  EXPECT_EQ(e->path(), "/sweep/vibration.gamma");
  EXPECT_NE(std::string(e->what()).find("at most 10000 values an axis"), std::string::npos) << e->what();
}

TEST(Sweep, RangeOverTheWholeDoubleLineNamesTheAxis) {
  json s = base();
  s["sweep"] = {{"vibration.gamma", {{"from", -1e308}, {"to", 1e308}, {"step", 1}}}};
  const auto e = test::spec_error_of([&] { expand_sweep(s, ""); });
  ASSERT_TRUE(e) << "an infinite range accepted";
  EXPECT_EQ(e->path(), "/sweep/vibration.gamma");
  EXPECT_NE(std::string(e->what()).find("gives inf values"), std::string::npos) << e->what();
}

TEST(Sweep, TooManyPointsNameTheAxisThatCrossesTheLimit) {
  json s = base();
  s["sweep"] = {{"vibration.gamma", {{"from", 0}, {"to", 999}, {"step", 1}}}};
  s["seeds"] = json::array();
  for (int i = 0; i < 101; ++i) s["seeds"].push_back(i);
  const auto e = test::spec_error_of([&] { expand_sweep(s, ""); });
  ASSERT_TRUE(e) << "101000 points accepted";
  EXPECT_EQ(e->path(), "/seeds");
  EXPECT_NE(std::string(e->what()).find("at most 100000 points"), std::string::npos) << e->what();
}

TEST(Sweep, SweptStringWithAPathIsOneSafeDirectoryName) {
  json s = base();
  s["sweep"] = {{"description", {"../../escape", "a/b", "a_b"}}};
  auto p = expand_sweep(s, "");
  ASSERT_EQ(p.size(), 3u);
  std::set<std::string> ids;
  for (const auto& q : p) {
    EXPECT_EQ(q.id.find('/'), std::string::npos) << q.id;
    EXPECT_EQ(q.id.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._=,+-"), std::string::npos)
        << q.id;
    ids.insert(q.id);
  }
  EXPECT_EQ(ids.size(), 3u) << "a/b and a_b share a directory";
  EXPECT_EQ(p[2].id, "002_description=a_b");  // an id of allowed characters is kept as it is
  EXPECT_EQ(p[0].spec["description"], "../../escape");  // the value itself is unchanged
}

TEST(Sweep, LongSweptStringGivesABoundedDistinctId) {
  json s = base();
  s["sweep"] = {{"description", {std::string(300, 'x'), std::string(299, 'x') + "y"}}};
  auto p = expand_sweep(s, "");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_LE(p[0].id.size(), 100u);
  EXPECT_LE(p[1].id.size(), 100u);
  EXPECT_NE(p[0].id, p[1].id);
}

TEST(Sweep, CommittedResultDirectoriesAreStillThePointIds) {
  // Resuming and the report find a finished point by its directory: the ids of the committed
  // experiments must not change.
  namespace fs = std::filesystem;
  const fs::path results = test::source_dir() / "results/experiments";
  int checked = 0;
  for (const auto& dir : fs::directory_iterator(results)) {
    const fs::path spec_file = test::source_dir() / "experiments" / (dir.path().filename().string() + ".json");
    if (!dir.is_directory() || !fs::exists(spec_file)) continue;
    std::set<std::string> ids;
    for (const auto& q : expand_sweep(test::read_json(spec_file), "")) ids.insert(q.id);
    for (const auto& point : fs::directory_iterator(dir.path())) {
      // A sweep's own hidden directories (the settle cache) are not points.
      if (!point.is_directory() || point.path().filename().string().starts_with(".")) continue;
      EXPECT_TRUE(ids.count(point.path().filename().string())) << point.path();
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace shaker
