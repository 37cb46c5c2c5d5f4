// Benchmarks in the CLI: alternating rounds of several configurations give one entry per
// configuration with its round count and min <= median; a sweep is timed point by point; the
// single-configuration output other tools parse keeps its text and JSON.

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "bench/bench_rounds.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"
#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;

/// 50 particles at t_c/5: a bench of one cycle takes a few tens of milliseconds.
json tiny_bed() {
  json spec = test::small_shaken_bed(50, 8);
  spec["time_step"] = {{"dt", 4e-6}};
  spec["run"]["settle"] = {{"min_time", 0.02}, {"max_time", 0.05}};
  return spec;
}

void expect_min_le_median(const json& c, const char* key) {
  SCOPED_TRACE(key);
  ASSERT_TRUE(c.contains(key));
  EXPECT_GT(c[key]["min"].get<double>(), 0);
  EXPECT_LE(c[key]["min"].get<double>(), c[key]["median"].get<double>());
}

TEST(BenchRounds, OneEntryPerConfigurationWithRoundCountsAndMinAtMostMedian) {
  std::vector<BenchConfiguration> configurations;
  for (int k : {1, 2}) {  // one thread each: two threads on a loaded two-core machine take minutes
    BenchConfiguration c;
    c.spec = tiny_bed();
    c.spec["vibration"]["amplitude_over_d"] = 0.5 * k;
    c.scene = parse_scene(c.spec);
    c.backend = &find_backend("native", "test");
    c.label = "a" + std::to_string(k);
    c.identity = {{"case", k}};
    configurations.push_back(c);
  }
  BenchRoundsOptions o;
  o.rounds = 3;
  o.repeats = 1;
  o.cycles = 1;
  std::vector<std::string> order;
  o.on_start = [&](int round, const BenchConfiguration& c) { order.push_back(std::to_string(round) + c.label); };
  const json out = run_bench_rounds(configurations, o);
  // Alternating: every configuration once per round, in turn.
  EXPECT_EQ(order, (std::vector<std::string>{"0a1", "0a2", "1a1", "1a2", "2a1", "2a2"}));
  ASSERT_EQ(out["configurations"].size(), 2u);
  EXPECT_EQ(out["rounds"], 3);
  for (std::size_t i = 0; i < 2; ++i) {
    const json& c = out["configurations"][i];
    EXPECT_EQ(c["threads"], 1);
    EXPECT_EQ(c["case"], i + 1);
    EXPECT_EQ(c["rounds"], 3);
    EXPECT_EQ(c["repeats"], 3);
    EXPECT_EQ(c["round_min_ns_per_particle_step"].size(), 3u);
    EXPECT_EQ(c["round_min_ns_per_particle_step_with_observers"].size(), 3u);
    EXPECT_EQ(c["particles"], 50);
    expect_min_le_median(c, "ns_per_particle_step");
    expect_min_le_median(c, "ns_per_particle_step_with_observers");
  }
  EXPECT_NE(format_bench_rounds(out).find("a2"), std::string::npos);
}

TEST(BenchCli, VariantRoundsPrintJsonAndWriteTheSameFile) {
  test::TempDir dir;
  test::write_json(dir / "bed.json", tiny_bed());
  auto r = test::run_shaker("bench '" + (dir / "bed.json").string() +
                            "' --variant vibration.amplitude_over_d=0.5 --variant vibration.amplitude_over_d=1,container.width_over_d=9"
                            " --rounds 2 --cycles 1 --json --quiet --out '" + (dir / "rounds.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json file = test::read_json(dir / "rounds.json");
  ASSERT_EQ(file["configurations"].size(), 2u);
  EXPECT_EQ(file["configurations"][1]["sets"], json({"vibration.amplitude_over_d=1", "container.width_over_d=9"}));
  for (const auto& c : file["configurations"]) {
    EXPECT_EQ(c["rounds"], 2);
    EXPECT_EQ(c["repeats"], 2);  // --rounds without --repeat: one repeat a round
    expect_min_le_median(c, "ns_per_particle_step");
  }
  EXPECT_NE(r.output.find("\"configurations\""), std::string::npos);
}

TEST(BenchCli, CompareTimesTheOtherBinaryAndThisOneAlikeInSubprocessesInTheSameRounds) {
  test::TempDir dir;
  test::write_json(dir / "bed.json", tiny_bed());
  auto r = test::run_shaker("bench '" + (dir / "bed.json").string() + "' --compare '" SHAKER_EXE "' --rounds 2 --cycles 1 --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json out = json::parse(r.output);
  ASSERT_EQ(out["configurations"].size(), 2u);
  EXPECT_EQ(out["configurations"][0]["binary"], "");
  EXPECT_EQ(out["configurations"][1]["binary"], SHAKER_EXE);
  for (const auto& c : out["configurations"]) {
    EXPECT_EQ(c["timed_in"], "a subprocess");
    EXPECT_EQ(c["rounds"], 2);
    EXPECT_EQ(c["particles"], 50);
    expect_min_le_median(c, "ns_per_particle_step");
  }
}

TEST(BenchCli, SweepIsTimedPointByPointOneRowEach) {
  test::TempDir dir;
  json spec = tiny_bed();
  spec["sweep"] = {{"vibration.amplitude_over_d", {0.8, 1.0}}};
  test::write_json(dir / "sweep.json", spec);
  auto r = test::run_shaker("bench '" + (dir / "sweep.json").string() + "' --cycles 1 --repeat 1 --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json out = json::parse(r.output);
  ASSERT_EQ(out["configurations"].size(), 2u);
  EXPECT_EQ(out["rounds"], 1);
  EXPECT_NE(out["configurations"][0]["point"], out["configurations"][1]["point"]);
  EXPECT_EQ(out["configurations"][1]["values"]["vibration.amplitude_over_d"], 1.0);
}

TEST(BenchCli, SingleConfigurationKeepsItsTextAndJson) {
  test::TempDir dir;
  test::write_json(dir / "bed.json", tiny_bed());
  auto text = test::run_shaker("bench '" + (dir / "bed.json").string() + "' --cycles 1 --repeat 1");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("  ns per particle-step      min "), std::string::npos) << text.output;
  auto js = test::run_shaker("bench '" + (dir / "bed.json").string() + "' --cycles 1 --repeat 2 --json");
  ASSERT_EQ(js.exit_code, 0) << js.output;
  const json out = json::parse(js.output);
  for (const char* key : {"backend", "spec", "particles", "dt_s", "steps_per_cycle", "cycles_per_repeat", "repeats", "threads",
                          "observer_overhead", "us_per_step", "s_per_simulated_cycle", "contacts_per_particle_step",
                          "neighbour_rebuilds_per_repeat", "host", "memory_bytes_per_particle", "build", "version"})
    EXPECT_TRUE(out.contains(key)) << key;
  EXPECT_EQ(out["repeats"], 2);
  expect_min_le_median(out, "ns_per_particle_step");
  expect_min_le_median(out, "ns_per_particle_step_with_observers");
}

TEST(BenchCli, BadVariantAndUnknownCpuNameTheFlag) {
  test::TempDir dir;
  test::write_json(dir / "bed.json", tiny_bed());
  auto v = test::run_shaker("bench '" + (dir / "bed.json").string() + "' --variant nonsense --cycles 1");
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_NE(v.output.find("--variant"), std::string::npos) << v.output;
  auto c = test::run_shaker("bench '" + (dir / "bed.json").string() + "' --cpus 4000 --cycles 1");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.output.find("--cpus"), std::string::npos) << c.output;
}

}  // namespace
}  // namespace shaker
