// The machine-time account of finished runs: wall times summed per experiment and backend, one
// settled bed counted per settle-cache key, and the cache's saving equal to the settling the
// second point of a bed did again.

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "study/machine_time/machine_time.h"
#include "run/run.h"
#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shaker {
namespace {

nlohmann::json tiny_bed(double amplitude_over_d) {
  nlohmann::json s = test::read_json(test::source_dir() / "experiments/baseline.json");
  s["particles"] = {{"count", 40}, {"diameter", {{"min", 0.0009}, {"max", 0.0011}}}, {"density", 2500}};
  s["container"] = {{"width_over_d", 8}, {"wall_height_over_d", 40}};
  s["vibration"]["amplitude_over_d"] = amplitude_over_d;
  s["run"] = {{"settle", {{"min_time", 0.02}, {"max_time", 0.3}}}, {"warmup_cycles", 1}, {"measure_cycles", 2}};
  s["observables"] = nlohmann::json::array();
  return s;
}

TEST(MachineTime, SumsWallTimesPerExperimentAndCountsASharedBedOnce) {
  test::TempDir dir;
  std::vector<nlohmann::json> records;
  for (const auto& [point, amplitude] : std::vector<std::pair<std::string, double>>{{"a", 1.0}, {"b", 1.2}}) {
    RunOptions opt;
    opt.quiet = true;
    opt.out_dir = dir / "sweep" / point;
    const Scene s = parse_scene(tiny_bed(amplitude));
    records.push_back(run_scene(s, find_backend("native", "/backend"), opt).result);
  }
  const auto rows = machine_time({dir.path()}, {"native"});
  ASSERT_EQ(rows.size(), 1u);
  const MachineTimeRow& r = rows[0];
  EXPECT_EQ(r.experiment, "sweep");
  EXPECT_EQ(r.runs, 2);
  EXPECT_EQ(r.settled_beds, 1);  // the amplitude acts only once the container moves
  EXPECT_DOUBLE_EQ(r.machine_s, records[0]["wall_time_s"].get<double>() + records[1]["wall_time_s"].get<double>());
  // The second point's settling, at its own cost per step.
  const nlohmann::json& b = records[1];
  const double expected = b["settle"]["time_s"].get<double>() / b["dt_s"].get<double>() * b["particles"].get<double>() *
                          b["ns_per_particle_step"].get<double>() * 1e-9;
  EXPECT_NEAR(r.cache_saving_s, expected, 1e-9 * expected);
  EXPECT_GT(r.cache_saving_s, 0);
  // Without an exact restart nothing is saved.
  EXPECT_EQ(machine_time({dir.path()}, {})[0].cache_saving_s, 0);
}

}  // namespace
}  // namespace shaker
