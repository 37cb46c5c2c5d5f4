// run.until: rounds of doubling cycle counts until every named interval is tight enough, each a
// complete run from the same seed, so the record is exactly the run of its final cycle count.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace shaker {
namespace {

using json = nlohmann::json;

/// A small shaken bed (120 grains, W/d = 12) with the wall-shear observer.
json small_bed() {
  json spec = test::read_json(test::source_dir() / "experiments/baseline.json");
  spec["particles"]["count"] = 120;
  spec["container"]["width_over_d"] = 12;
  spec["run"] = {{"settle", {{"min_time", 0.02}, {"max_time", 0.05}}}, {"warmup_cycles", 0}, {"measure_cycles", 2}};
  spec["observables"] = json::array({"wall_shear"});
  return spec;
}

json run(const test::TempDir& dir, const json& spec, const std::string& name, int* exit_code = nullptr) {
  test::write_json(dir / (name + ".json"), spec);
  auto r = test::run_shaker("run '" + (dir / (name + ".json")).string() + "' --quiet --out '" + (dir / name).string() + "'");
  if (exit_code) *exit_code = r.exit_code;
  else EXPECT_EQ(r.exit_code, 0) << r.output;
  return r.exit_code == 0 ? test::read_json(dir / name / "result.json") : json(r.output);
}

TEST(StoppingRule, AnIntervalAlreadyTightStopsAfterTheFirstRound) {
  test::TempDir dir;
  json spec = small_bed();
  spec["run"]["until"] = {{"observables.wall_shear.net_tangential_N", {{"ci_half_width_abs", 1.0}}}, {"max_cycles", 8}};
  const json r = run(dir, spec, "loose");
  ASSERT_TRUE(r.contains("stopping"));
  EXPECT_EQ(r["stopping"]["reason"], "every interval met its limit");
  EXPECT_EQ(r["stopping"]["rounds"].size(), 1u);
  EXPECT_EQ(r["stopping"]["measure_cycles"], 2);
  EXPECT_EQ(r["observables"]["wall_shear"]["cycles"], 2);
}

TEST(StoppingRule, AnUnreachableLimitDoublesUpToMaxCyclesAndEqualsThePlainRun) {
  test::TempDir dir;
  json spec = small_bed();
  spec["run"]["until"] = {{"observables.wall_shear.net_tangential_N", {{"ci_half_width_rel", 1e-9}}}, {"max_cycles", 6}};
  const json r = run(dir, spec, "tight");
  ASSERT_TRUE(r.contains("stopping"));
  EXPECT_EQ(r["stopping"]["reason"], "max_cycles reached with an interval above its limit");
  EXPECT_FALSE(r["stopping"]["met"].get<bool>());
  // 2, 4, then 6 (capped) cycles.
  ASSERT_EQ(r["stopping"]["rounds"].size(), 3u);
  EXPECT_EQ(r["stopping"]["rounds"][1]["measure_cycles"], 4);
  EXPECT_EQ(r["stopping"]["rounds"][2]["measure_cycles"], 6);
  EXPECT_FALSE(r["stopping"]["rounds"][0]["criteria"]["observables.wall_shear.net_tangential_N"]["met"].get<bool>());
  EXPECT_EQ(r["observables"]["wall_shear"]["cycles"], 6);
  // The record is the plain 6-cycle run, bit for bit.
  json plain = small_bed();
  plain["run"]["measure_cycles"] = 6;
  const json p = run(dir, plain, "plain");
  EXPECT_EQ(r["final_state_hash"], p["final_state_hash"]);
  EXPECT_EQ(r["observables"]["wall_shear"]["net_tangential_N"], p["observables"]["wall_shear"]["net_tangential_N"]);
}

TEST(StoppingRule, AKilledRuleDoesNotRunItsEndedRoundsAgainAndADamagedNoteIsIgnored) {
  test::TempDir dir;
  json spec = small_bed();
  spec["run"]["until"] = {{"observables.wall_shear.net_tangential_N", {{"ci_half_width_rel", 1e-9}}}, {"max_cycles", 64}};
  test::write_json(dir / "s.json", spec);
  const std::string run = "'" + std::string(SHAKER_EXE) + "' run '" + (dir / "s.json").string() + "' --quiet --out ";
  // SIGKILL once the first round's outcome is noted (rounds of 2, 4, ... 64 cycles: the rule is then mid-way).
  const std::string out = (dir / "killed").string();
  auto killed = test::run_and_kill_when(run + "'" + out + "'", "[ -f '" + out + "/rounds.json' ]", 2000, 0.005);
  ASSERT_TRUE(std::filesystem::exists(dir / "killed" / "rounds.json")) << killed.output;
  ASSERT_FALSE(std::filesystem::exists(dir / "killed" / "result.json"));
  auto again = test::run_command(run + "'" + out + "'");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const json r = test::read_json(dir / "killed" / "result.json");
  ASSERT_EQ(r["stopping"]["rounds"].size(), 6u);
  EXPECT_TRUE(r["stopping"]["rounds"][0].value("from_rounds_note", false));
  EXPECT_FALSE(r["stopping"]["rounds"][5].value("from_rounds_note", false));
  EXPECT_FALSE(std::filesystem::exists(dir / "killed" / "rounds.json"));
  // The same record as a rule never interrupted, whose note was damaged: it runs every round.
  std::filesystem::create_directories(dir / "damaged");
  std::ofstream(dir / "damaged" / "rounds.json") << "{\"not\": [1, 2";
  ASSERT_EQ(test::run_command(run + "'" + (dir / "damaged").string() + "'").exit_code, 0);
  const json d = test::read_json(dir / "damaged" / "result.json");
  EXPECT_FALSE(d["stopping"]["rounds"][0].value("from_rounds_note", false));
  EXPECT_EQ(r["final_state_hash"], d["final_state_hash"]);
  ASSERT_EQ(d["stopping"]["rounds"].size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(r["stopping"]["rounds"][k]["criteria"], d["stopping"]["rounds"][k]["criteria"]) << k;
  EXPECT_EQ(r["observables"]["wall_shear"]["net_tangential_N"], d["observables"]["wall_shear"]["net_tangential_N"]);
}

TEST(StoppingRule, BadRulesAreRefusedNamingTheField) {
  test::TempDir dir;
  auto refused = [&](const json& until, const std::string& field) {
    json spec = small_bed();
    spec["run"]["until"] = until;
    int code = 0;
    const json out = run(dir, spec, "bad", &code);
    EXPECT_EQ(code, 2) << until.dump();
    EXPECT_NE(out.get<std::string>().find(field), std::string::npos) << out.get<std::string>();
    EXPECT_FALSE(std::filesystem::exists(dir / "bad" / "result.json"));
  };
  refused({{"observables.convection.left.J_per_cycle", {{"ci_half_width_rel", 0.1}}}, {"max_cycles", 8}},
          "/run/until/observables.convection.left.J_per_cycle");  // convection is not requested
  refused({{"observables.wall_shear.net_tangential_N", {{"ci_half_width_rel", 0.1}}}}, "/run/until/max_cycles");
  refused({{"observables.wall_shear.net_tangential_N", {{"ci_half_width_rel", 0.1}}}, {"max_cycles", 1}},
          "/run/until/max_cycles");  // below measure_cycles
  refused({{"observables.wall_shear.net_tangential_N", {{"half_width", 0.1}}}, {"max_cycles", 8}},
          "/run/until/observables.wall_shear.net_tangential_N/half_width");
  refused({{"wall_shear.net", {{"ci_half_width_rel", 0.1}}}, {"max_cycles", 8}}, "/run/until/wall_shear.net");
  refused({{"observables.wall_shear.no_such_value", {{"ci_half_width_rel", 0.1}}}, {"max_cycles", 4}},
          "/run/until/observables.wall_shear.no_such_value");
}

}  // namespace
}  // namespace shaker
