// Nothing in a spec is silently dropped: every leaf of every experiment spec point is, for each
// backend, either used or listed in its ignored_fields (and never both).

#include <algorithm>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "run/sweep.h"
#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shaker {
namespace {

void check_partition(const std::filesystem::path& file, const std::string& where) {
  for (const auto& [id, spec] : test::experiment_scene_specs(file)) {
    Scene s = parse_scene(spec);
    for (const auto& b : backend_table()) {
      auto used = b.used_fields(s), ignored = b.ignored_fields(s);
      std::set<std::string> u(used.begin(), used.end()), ig(ignored.begin(), ignored.end());
      for (const auto& leaf : s.leaves) {
        bool in_u = u.count(leaf) > 0, in_i = ig.count(leaf) > 0;
        EXPECT_TRUE(in_u != in_i) << where << " " << id << " " << b.name << ": " << leaf
                                  << (in_u ? " both used and ignored" : " neither used nor ignored");
      }
      EXPECT_EQ(u.size() + ig.size(), s.leaves.size()) << where << " " << b.name;
    }
  }
}

TEST(FieldUsage, EveryBaselineLeafIsUsedOrIgnoredByEachBackend) {
  auto spec = test::read_json(test::source_dir() / "experiments/baseline.json");
  check_partition(test::source_dir() / "experiments/baseline.json", "baseline");
  // Box2D ignores the springs and the dashpot of Table 1 (it derives e from them: reported).
  Scene s = parse_scene(spec);
  auto ignored = find_backend("box2d", "").ignored_fields(s);
  EXPECT_NE(std::find(ignored.begin(), ignored.end(), "/materials/particle_particle/k_t"), ignored.end());
  EXPECT_NE(std::find(ignored.begin(), ignored.end(), "/time_step/dt"), ignored.end());
  auto native_ignored = find_backend("native", "").ignored_fields(s);
  EXPECT_TRUE(native_ignored.empty());
}

TEST(FieldUsage, EveryExperimentSpecPointIsPartitionedForEachBackend) {
  for (const auto& f : std::filesystem::directory_iterator(test::source_dir() / "experiments"))
    if (f.path().extension() == ".json") check_partition(f.path(), f.path().filename().string());
}

}  // namespace
}  // namespace shaker
