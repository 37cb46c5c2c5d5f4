// Every leaf of a spec is either used by the Box2D backend or listed as ignored, never both.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>

#include <gtest/gtest.h>

#include "box2d_backend/box2d_backend.h"
#include "run/sweep.h"
#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;

/// An experiments-style spec touching every section (Table 1 values, k and nu given).
json table1_spec() {
  return json::parse(R"({
    "description": "Table 1 baseline",
    "seed": 7,
    "backend": "box2d",
    "contact_model": "hertz_mindlin",
    "particles": {"bed_depth_over_d": 20, "diameter": {"min": 0.9e-3, "max": 1.1e-3}, "density": 2500,
                  "inertia": "solid_sphere"},
    "container": {"width_over_d": 50, "wall_height_over_d": 100, "walls": ["floor", "left", "right"]},
    "vibration": {"frequency": 20, "gamma": 1.61, "ramp_cycles": 2},
    "materials": {
      "particle_particle": {"k_n": 5289, "nu_n": 8.337e-3, "k_t": 5289, "mu": 1.0},
      "particle_wall": {"k_n": 10580, "nu_n": 1.667e-2, "k_t": 10580, "mu": 1.0}},
    "time_step": {"dt": 3.504e-6},
    "run": {"settle": {"min_time": 0.05, "max_time": 0.5}, "warmup_cycles": 5, "measure_cycles": 100},
    "observables": ["convection", "wall_shear"],
    "gravity": 9.81,
    "native": {"clamp_normal": false, "skin_over_d": 0.2, "guard_interval": 32},
    "box2d": {"steps_per_cycle": 2000, "velocity_iterations": 8, "position_iterations": 3,
              "length_unit": 1e-3, "static_dt": 2.5e-5, "wall_thickness_over_d": 5}
  })");
}

void expect_partition(const Scene& s) {
  auto used = box2d_used_fields(s), ignored = box2d_ignored_fields(s);
  std::set<std::string> u(used.begin(), used.end()), g(ignored.begin(), ignored.end());
  std::set<std::string> all(s.leaves.begin(), s.leaves.end());
  for (const auto& p : u) EXPECT_FALSE(g.count(p)) << p << " is both used and ignored";
  std::set<std::string> both = u;
  both.insert(g.begin(), g.end());
  EXPECT_EQ(both, all);
  EXPECT_EQ(used.size() + ignored.size(), s.leaves.size());
}

bool has(const std::vector<std::string>& v, const std::string& p) { return std::find(v.begin(), v.end(), p) != v.end(); }

TEST(Box2DFields, UsedAndIgnoredPartitionTheLeaves) {
  json spec = table1_spec();
  expect_partition(parse_scene(spec));
  // Restitution instead of dashpots, a static scene, a scene without a container.
  spec["materials"]["particle_particle"] = {{"k_n", 5289}, {"restitution", 0.8}, {"mu", 0.5}};
  spec["materials"].erase("particle_wall");
  expect_partition(parse_scene(spec));
  spec.erase("vibration");
  expect_partition(parse_scene(spec));
  json pair = json::parse(R"({
    "particles": {"list": [{"x": 0, "y": 0, "d": 1e-3, "vx": 0.1}, {"x": 2e-3, "y": 0, "d": 1e-3, "omega": 1}]},
    "materials": {"particle_particle": {"k_n": 5289, "nu_n": 8.337e-3, "mu": 0.5},
                  "particle_wall": {"k_n": 1e4, "restitution": 0.5}},
    "gravity": 0, "run": {"duration": 0.01}, "box2d": {"wall_thickness_over_d": 3}})");
  expect_partition(parse_scene(pair));
}

TEST(Box2DFields, IgnoresSpringsDashpotsTimeStepAndNativeSettings) {
  Scene s = parse_scene(table1_spec());
  auto ignored = box2d_ignored_fields(s), used = box2d_used_fields(s);
  for (const char* p : {"/materials/particle_particle/k_t", "/materials/particle_wall/k_t", "/time_step/dt",
                        "/native/skin_over_d", "/native/guard_interval", "/contact_model", "/box2d/static_dt"})
    EXPECT_TRUE(has(ignored, p)) << p;
  // Without a restitution, e comes from k_n and nu_n (and clamping changes that e).
  for (const char* p : {"/materials/particle_particle/k_n", "/materials/particle_particle/nu_n",
                        "/materials/particle_wall/k_n", "/materials/particle_wall/nu_n", "/native/clamp_normal",
                        "/materials/particle_wall/mu", "/box2d/steps_per_cycle", "/box2d/length_unit",
                        "/vibration/gamma", "/particles/inertia", "/run/measure_cycles"})
    EXPECT_TRUE(has(used, p)) << p;
}

TEST(Box2DFields, StiffnessIsIgnoredWhenRestitutionIsGiven) {
  json spec = table1_spec();
  spec["materials"]["particle_particle"] = {{"k_n", 5289}, {"restitution", 0.8}, {"k_t", 5289}, {"mu", 1}};
  spec["materials"]["particle_wall"] = {{"k_n", 10580}, {"restitution", 0.8}, {"mu", 1}};
  Scene s = parse_scene(spec);
  auto ignored = box2d_ignored_fields(s);
  for (const char* p : {"/materials/particle_particle/k_n", "/materials/particle_wall/k_n", "/native/clamp_normal"})
    EXPECT_TRUE(has(ignored, p)) << p;
  EXPECT_TRUE(has(box2d_used_fields(s), "/materials/particle_particle/restitution"));
}

TEST(Box2DFields, DescribeListsTheIgnoredFieldsWithReasons) {
  Scene s = parse_scene(table1_spec());
  json d = describe_box2d(s);
  ASSERT_TRUE(d["ignored_fields"].is_object());
  EXPECT_EQ(d["ignored_fields"].size(), box2d_ignored_fields(s).size());
  for (const auto& p : box2d_ignored_fields(s)) EXPECT_FALSE(d["ignored_fields"][p].get<std::string>().empty()) << p;
}

}  // namespace
}  // namespace shaker

namespace shaker {
namespace {

TEST(Box2DFields, ExperimentSpecsArePartitioned) {
  // Every point of every spec shipped in experiments/ (sweeps expanded), run on Box2D.
  const auto dir = test::source_dir() / "experiments";
  int specs = 0, points = 0;
  if (std::filesystem::exists(dir)) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
      if (entry.path().extension() != ".json") continue;
      SCOPED_TRACE(entry.path().string());
      ++specs;
      for (auto& [id, spec] : test::experiment_scene_specs(entry.path())) {
        SCOPED_TRACE(id);
        spec["backend"] = "box2d";
        expect_partition(parse_scene(spec));
        ++points;
      }
    }
  }
  std::cout << "[measured] experiments/: " << specs << " specs, " << points << " points partitioned\n";
}

}  // namespace
}  // namespace shaker
