// The stability study: spec parsing, classification by the oracles, and a two-case end-to-end run
// whose classes are known in advance (one time step refused by the check, one stable bed).

#include <gtest/gtest.h>

#include "app/stability_command.h"
#include "backends/backend_table.h"
#include "report/stability_map.h"
#include "study/stability/stability_spec.h"
#include "study/stability/stability_verdict.h"
#include "support/test_support.h"
#include "util/spec_error.h"

namespace shaker {
namespace {

nlohmann::json audit_block(double overlap, double com, double com_se, double ke, double ke_se) {
  return {{"frames", 10}, {"non_finite_frames", 0}, {"escapes", 0}, {"max_overlap_fraction", overlap},
          {"overlap_limit", 0.1}, {"max_energy_ratio", 1.0}, {"energy_limit", 20.0},
          {"com_over_d", {{"mean", com}, {"se", com_se}}}, {"ke_rel_J", {{"mean", ke}, {"se", ke_se}}}};
}

CaseRun ran(const nlohmann::json& audit) {
  CaseRun r;
  r.result = {{"status", "ok"},
              {"observables",
               {{"stability_audit", audit}, {"momentum_closure", {{"applicable", true}, {"status", "ok"}, {"ratio", 1.0}}}}}};
  return r;
}

TEST(StabilityVerdict, ARefusedSceneIsRefusedWithItsField) {
  CaseRun r;
  r.refused = true, r.error_path = "/time_step/dt", r.error_message = "dt exceeds the stable bound";
  auto v = classify_case(r, std::nullopt);
  EXPECT_EQ(v.cls, "refused");
  EXPECT_NE(v.summary.find("/time_step/dt"), std::string::npos);
}

TEST(StabilityVerdict, AGuardStopIsStoppedWithTheGuardKind) {
  CaseRun r;
  r.result = {{"status", "unstable"}, {"failure", {{"kind", "speed"}, {"step", 512}, {"message", "m"}}}};
  auto v = classify_case(r, std::nullopt);
  EXPECT_EQ(v.cls, "stopped");
  EXPECT_NE(v.summary.find("speed"), std::string::npos);
}

TEST(StabilityVerdict, AgreeingHalfStepAndCleanAuditIsStable) {
  auto v = classify_case(ran(audit_block(0.01, 5.0, 0.05, 1e-6, 1e-8)), ran(audit_block(0.01, 5.1, 0.05, 1.02e-6, 1e-8)));
  EXPECT_EQ(v.cls, "stable") << v.summary;
}

TEST(StabilityVerdict, AnOverlapBeyondTheLimitIsSilentlyWrong) {
  auto v = classify_case(ran(audit_block(0.15, 5.0, 0.05, 1e-6, 1e-8)), std::nullopt);
  EXPECT_EQ(v.cls, "silently_wrong");
  EXPECT_NE(v.summary.find("overlap"), std::string::npos);
}

TEST(StabilityVerdict, AHalfStepDisagreementBeyondThreeSigmaIsSilentlyWrong) {
  // |5.0 - 6.0| = 1.0 > 3 sqrt(2) 0.05 + 0.1 = 0.31
  auto v = classify_case(ran(audit_block(0.01, 5.0, 0.05, 1e-6, 1e-8)), ran(audit_block(0.01, 6.0, 0.05, 1e-6, 1e-8)));
  EXPECT_EQ(v.cls, "silently_wrong");
  EXPECT_NE(v.summary.find("half_step"), std::string::npos);
}

TEST(StabilityVerdict, AFailedClosureIsFlaggedNotSilent) {
  // The run's own momentum_closure check marked it suspect: wrong, but the user was told.
  CaseRun r = ran(audit_block(0.15, 5.0, 0.05, 1e-6, 1e-8));
  r.result["observables"]["momentum_closure"]["status"] = "suspect";
  auto v = classify_case(r, std::nullopt);
  EXPECT_EQ(v.cls, "flagged");
  EXPECT_NE(v.summary.find("overlap"), std::string::npos);  // every failed oracle is still listed
}

TEST(StabilitySpec, RejectsUnknownKeysAndDuplicateNamesNamingThePath) {
  nlohmann::json base = {{"particles", {{"count", 4}}}};
  nlohmann::json bad = {{"base", base}, {"cases", {{{"name", "a"}, {"axis", "x"}, {"value", "1"}, {"backend", "native"}, {"colour", 1}}}}};
  const auto e = test::spec_error_of([&] { parse_stability_spec(bad); });
  ASSERT_TRUE(e) << "an unknown case key accepted";
  EXPECT_EQ(e->path(), "/cases/0/colour");
  nlohmann::json c = {{"name", "a"}, {"axis", "x"}, {"value", "1"}, {"backend", "native"}};
  nlohmann::json dup = {{"base", base}, {"cases", {c, c}}};
  EXPECT_THROW(parse_stability_spec(dup), SpecError);
}

TEST(StabilitySpec, ANullOverrideRemovesTheFieldAndOthersAreSet) {
  nlohmann::json spec = {{"time_step", {{"dt", 1e-6}}}};
  apply_field(spec, "time_step.dt", nullptr);
  apply_field(spec, "time_step.fraction_of_contact_time", 0.1);
  EXPECT_FALSE(spec["time_step"].contains("dt"));
  EXPECT_DOUBLE_EQ(spec["time_step"]["fraction_of_contact_time"].get<double>(), 0.1);
}

// Seed replicates: a bed is chaotic, so the half-step check compares seed ensembles.
std::vector<CaseRun> seeds(std::initializer_list<double> com) {
  std::vector<CaseRun> out;
  for (double c : com) out.push_back(ran(audit_block(0.01, c, 0.01, 1e-6, 1e-8)));
  return out;
}

TEST(StabilityVerdict, AHalfStepShiftWithinTheSeedToSeedSpreadIsStable) {
  // One seed each: |10.2 - 10.4| = 0.2 > 3 sqrt(2) 0.01 + 0.1 = 0.142 fails. With three seeds the
  // ensembles' spread (sd 0.13 and 0.15, se 0.075 and 0.087) gives a tolerance 0.445 > |10.147 - 10.3|.
  EXPECT_EQ(classify_case(seeds({10.2}), seeds({10.4})).cls, "silently_wrong");
  auto v = classify_case(seeds({10.2, 10.25, 10.0}), seeds({10.4, 10.35, 10.15}));
  EXPECT_EQ(v.cls, "stable") << v.summary;
}

TEST(StabilityVerdict, AHalfStepShiftBeyondTheSeedToSeedSpreadIsSilentlyWrong) {
  // sd 0.05 per ensemble -> tolerance 3 sqrt(2) 0.029 + 0.1 = 0.222 < |10.1 - 11.1|.
  auto v = classify_case(seeds({10.05, 10.1, 10.15}), seeds({11.05, 11.1, 11.15}));
  EXPECT_EQ(v.cls, "silently_wrong");
  EXPECT_NE(v.summary.find("3 seeds each"), std::string::npos) << v.summary;
}

TEST(StabilityVerdict, ThreeSeedsThatAgreeByChanceDoNotShrinkTheToleranceBelowTheRunsOwnErrors) {
  // Identical seed means (sd 0) fall back to the runs' own standard errors: 3 sqrt(2) (0.3 / sqrt 3) + 0.1.
  std::vector<CaseRun> a, b;
  for (int k = 0; k < 3; ++k) {
    a.push_back(ran(audit_block(0.01, 10.0, 0.3, 1e-6, 1e-8)));
    b.push_back(ran(audit_block(0.01, 10.7, 0.3, 1e-6, 1e-8)));
  }
  EXPECT_EQ(classify_case(a, b).cls, "stable");  // 0.7 <= 0.835
}

TEST(StabilityVerdict, AGuardStopOfALaterSeedMakesTheCaseStoppedAndNamesTheSeed) {
  auto runs = seeds({10.0, 10.1});
  runs[1].result = {{"status", "unstable"}, {"failure", {{"kind", "overlap"}, {"step", 99}, {"message", "m"}}}};
  auto v = classify_case(runs, {});
  EXPECT_EQ(v.cls, "stopped");
  EXPECT_NE(v.summary.find("seed +1"), std::string::npos) << v.summary;
}

TEST(StabilityVerdict, AGuardStopOfAHalfStepRerunIsStoppedNotSilentlyWrong) {
  auto runs = seeds({10.0, 10.1}), halves = seeds({10.0, 10.1});
  halves[1].result = {{"status", "unstable"}, {"failure", {{"kind", "escape"}, {"step", 7}, {"message", "over a side wall"}}}};
  auto v = classify_case(runs, halves);
  EXPECT_EQ(v.cls, "stopped");
  EXPECT_NE(v.summary.find("half step, seed +1: guard \"escape\""), std::string::npos) << v.summary;
}

TEST(StabilitySpec, ReplicatesDefaultFromTheTopLevelAndAreRangeChecked) {
  nlohmann::json j = {{"base", {{"seed", 7}}}, {"replicates", 3},
                      {"cases", {{{"name", "a"}, {"axis", "x"}, {"value", "1"}, {"backend", "native"}},
                                 {{"name", "b"}, {"axis", "x"}, {"value", "2"}, {"backend", "native"}, {"replicates", 1}}}}};
  auto s = parse_stability_spec(j);
  EXPECT_EQ(s.cases[0].replicates, 3);
  EXPECT_EQ(s.cases[1].replicates, 1);
  EXPECT_EQ(replicate_spec(s.cases[0].spec, 2)["seed"], 9);
  j["cases"][1]["replicates"] = 0;
  const auto e = test::spec_error_of([&] { parse_stability_spec(j); });
  ASSERT_TRUE(e) << "replicates 0 accepted";
  EXPECT_EQ(e->path(), "/cases/1/replicates");
  EXPECT_NE(std::string(e->what()).find("[1, 20]"), std::string::npos);
}

TEST(StabilitySpec, HalfStepHalvesNativeDtAndDoublesBox2DSteps) {
  nlohmann::json s = {{"time_step", {{"fraction_of_contact_time", 0.1}}}};
  EXPECT_DOUBLE_EQ(find_backend("native", "").half_step(s, 4e-6, 100)["time_step"]["dt"].get<double>(), 2e-6);
  EXPECT_EQ(find_backend("box2d", "").half_step(s, 4e-6, 100)["box2d"]["steps_per_cycle"].get<long>(), 200);
}

TEST(StabilitySpec, ACaseOnAnUnknownBackendNamesTheField) {
  nlohmann::json j = {{"base", nlohmann::json::object()},
                      {"cases", {{{"name", "a"}, {"axis", "x"}, {"value", "1"}, {"backend", "bullet"}}}}};
  const auto e = test::spec_error_of([&] { parse_stability_spec(j); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->path(), "/cases/0/backend");
  EXPECT_NE(std::string(e->what()).find("allowed: native, box2d"), std::string::npos) << e->what();
}

TEST(StabilityCommand, ClassifiesARefusedStepAndAStableBedAndWritesTheMap) {
  test::TempDir dir;
  nlohmann::json base = test::read_json(test::source_dir() / "experiments" / "stability.json")["base"];
  base["container"] = {{"width_over_d", 8}, {"wall_height_over_d", 40}};
  base["particles"]["bed_depth_over_d"] = 3;
  base["run"] = {{"settle", {{"min_time", 0.02}, {"max_time", 0.05}}}, {"warmup_cycles", 0}, {"measure_cycles", 2}};
  nlohmann::json spec = {{"base", base},
                         {"cases",
                          {{{"name", "ok"}, {"axis", "a"}, {"value", "1"}, {"backend", "native"}},
                           {{"name", "too_coarse"}, {"axis", "a"}, {"value", "2"}, {"backend", "native"},
                            {"set", {{"time_step.dt", nullptr}, {"time_step.fraction_of_contact_time", 0.6}}}}}}};
  test::write_json(dir / "s.json", spec);
  StabilityArgs a;
  a.spec = (dir / "s.json").string();
  a.out = (dir / "out").string();
  a.quiet = true;
  a.jobs = 1;
  ASSERT_EQ(command_stability(a), 0);
  auto doc = test::read_json(dir / "out" / "stability.json");
  ASSERT_EQ(doc["cases"].size(), 2u);
  EXPECT_EQ(doc["cases"][0]["verdict"]["class"], "stable") << doc["cases"][0]["verdict"]["summary"];
  EXPECT_EQ(doc["cases"][1]["verdict"]["class"], "refused");
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "stability_map.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "ok" / "half_step" / "result.json"));

  // Adding a seed replicate reruns only the new seed: the stored first seed is read back.
  const auto stamp = std::filesystem::last_write_time(dir / "out" / "ok" / "run" / "result.json");
  spec["cases"][0]["replicates"] = 2;
  test::write_json(dir / "s.json", spec);
  a.only = "ok";
  ASSERT_EQ(command_stability(a), 0);
  EXPECT_EQ(std::filesystem::last_write_time(dir / "out" / "ok" / "run" / "result.json"), stamp);
  auto rep = test::read_json(dir / "out" / "ok" / "seed+1" / "run" / "result.json");
  EXPECT_EQ(rep["seed"], base["seed"].get<int>() + 1);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "ok" / "seed+1" / "half_step" / "result.json"));
}

}  // namespace
}  // namespace shaker
