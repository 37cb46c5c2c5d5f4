// The CLI end to end: a ten-line two-particle spec runs and writes a complete record, runs are
// reproducible across processes, a numerical failure exits 3 with status "unstable", and the
// exit codes and help are as documented.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "support/small_scenes.h"
#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;

json two_particles() {
  // About ten lines: no container, vibration or observables.
  return json::parse(R"({
    "particles": {"density": 2500, "list": [
      {"x": 0.0,    "y": 0.0, "d": 1e-3, "vx":  0.25},
      {"x": 0.0011, "y": 0.0, "d": 1e-3, "vx": -0.25}]},
    "materials": {"particle_particle": {"k_n": 5289, "nu_n": 8.337e-3, "mu": 0.5}},
    "gravity": 0,
    "time_step": {"fraction_of_contact_time": 0.02},
    "run": {"duration": 2e-3}
  })");
}

TEST(Cli, TwoParticleSpecRunsAndWritesACompleteRecord) {
  test::TempDir dir;
  test::write_json(dir / "two.json", two_particles());
  auto r = test::run_shaker("run '" + (dir / "two.json").string() + "' --quiet --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  json res = test::read_json(dir / "out" / "result.json");
  for (const char* key : {"schema_version", "backend", "contact_model", "spec", "ignored_fields", "active", "seed",
                          "threads", "version", "build", "host", "wall_time_s", "steps", "particles",
                          "ns_per_particle_step", "status", "observables"})
    EXPECT_TRUE(res.contains(key)) << key;
  EXPECT_EQ(res["status"], "ok");
  EXPECT_EQ(res["particles"], 2);
  // Head-on: momentum conserved, separation speed = e * approach speed (e = 0.800, mean pair).
  auto vx = res["final_state"]["vx"];
  EXPECT_NEAR(vx[0].get<double>() + vx[1].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR((vx[1].get<double>() - vx[0].get<double>()) / 0.5, 0.80, 0.02);
}

TEST(Cli, TwoParticleSpecRunsOnBox2DThroughTheBackendSwitch) {
  test::TempDir dir;
  test::write_json(dir / "two.json", two_particles());
  auto r = test::run_shaker("run '" + (dir / "two.json").string() + "' --backend box2d --quiet --out '" +
                            (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  json res = test::read_json(dir / "out" / "result.json");
  EXPECT_EQ(res["backend"], "box2d");
  EXPECT_EQ(res["status"], "ok");
  // Box2D ignores the spring constants and the native time step; it must say so.
  EXPECT_FALSE(res["ignored_fields"].empty());
  auto vx = res["final_state"]["vx"];
  EXPECT_NEAR(vx[0].get<double>() + vx[1].get<double>(), 0.0, 1e-9);
  // Restitution derived from k and nu for the mean pair (0.800), applied by Box2D.
  EXPECT_NEAR((vx[1].get<double>() - vx[0].get<double>()) / 0.5, 0.80, 0.01);
}

TEST(Cli, SameSpecGivesTheSameStateHashInTwoProcesses) {
  test::TempDir dir;
  json spec = test::read_json(test::source_dir() / "experiments/baseline.json");
  spec["particles"]["count"] = 120;
  spec["container"]["width_over_d"] = 12;
  spec["run"] = {{"settle", {{"min_time", 0.02}, {"max_time", 0.05}}}, {"warmup_cycles", 0}, {"measure_cycles", 1}};
  spec["observables"] = json::array();
  test::write_json(dir / "s.json", spec);
  std::string hashes[2];
  for (int k = 0; k < 2; ++k) {
    auto out = dir / ("o" + std::to_string(k));
    auto r = test::run_shaker("run '" + (dir / "s.json").string() + "' --quiet --out '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    hashes[k] = test::read_json(out / "result.json")["final_state_hash"];
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

TEST(Cli, NumericalBlowUpExitsThreeWithAnUnstableRecord) {
  test::TempDir dir;
  json spec = two_particles();
  // Table 1 stiffness x 1000 at the paper's dt: omega dt ~ 10, far beyond the bound of 2.
  spec["materials"]["particle_particle"]["k_n"] = 5.289e6;
  spec["time_step"] = {{"dt", 3.504e-6}};
  test::write_json(dir / "s.json", spec);
  auto refused = test::run_shaker("run '" + (dir / "s.json").string() + "' --quiet --out '" + (dir / "a").string() + "'");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  auto r = test::run_shaker("run '" + (dir / "s.json").string() + "' --allow-unstable --quiet --out '" +
                            (dir / "b").string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  json res = test::read_json(dir / "b" / "result.json");
  EXPECT_EQ(res["status"], "unstable");
  EXPECT_TRUE(res["failure"].contains("step"));
  EXPECT_TRUE(res["failure"].contains("particle"));
}

TEST(Cli, HelpAndVersionExitZeroAndUnknownOptionExitsTwo) {
  EXPECT_EQ(test::run_shaker("--version").exit_code, 0);
  EXPECT_EQ(test::run_shaker("run --help").exit_code, 0);
  EXPECT_EQ(test::run_shaker("validate --help").exit_code, 0);
  auto r = test::run_shaker("run x.json --backend bullet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::run_shaker("run /nonexistent/spec.json").exit_code, 2);
}

TEST(Cli, ValidatePrintsTheBaselineContactTimeAndRestitution) {
  auto r = test::run_shaker("validate '" + (test::source_dir() / "experiments/baseline.json").string() + "' --backend native --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  json v = json::parse(r.output);
  const json& law = v["backends"]["native"]["contact_law"];
  EXPECT_NEAR(law["mean_pair"]["contact_time_s"].get<double>(), 3.50e-5, 0.005e-5);
  EXPECT_NEAR(law["mean_pair"]["restitution"].get<double>(), 0.800, 0.0005);
  EXPECT_EQ(law["normal_force_clamped"], false);
  EXPECT_EQ(v["backends"]["native"]["time_step"]["steps_per_cycle"], 14270);
}

TEST(Cli, SetOverridesAFieldAndSweepDryRunListsPoints) {
  test::TempDir dir;
  json spec = test::read_json(test::source_dir() / "experiments/baseline.json");
  spec["sweep"] = {{"vibration.amplitude_over_d", {0.5, 1.0}}};
  spec["seeds"] = {1, 2};
  test::write_json(dir / "s.json", spec);
  auto r = test::run_shaker("run '" + (dir / "s.json").string() + "' --dry-run");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 point(s)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("001_amplitude_over_d=0.5_s2"), std::string::npos) << r.output;
  auto v = test::run_shaker("validate '" + (test::source_dir() / "experiments/baseline.json").string() +
                            "' --set vibration.gamma=1.0 --backend native --json");
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NEAR(json::parse(v.output)["scene"]["vibration"]["gamma"].get<double>(), 1.0, 1e-9);
}

TEST(Cli, EveryCommittedExperimentValidates) {
  // validate checks the backends a spec runs on; another backend that would refuse a point (Box2D
  // at 5 Hz and 2000 steps per cycle in the amplitude sweep) is a note, not a failure.
  // An experiment the suite runs past the step guard (allow_unstable) is validated the same way.
  std::set<std::string> unstable;
  const json suite = test::read_json(test::source_dir() / "experiments/suite.json");
  for (const auto& x : suite["experiments"])
    if (x.value("allow_unstable", false)) unstable.insert(x["name"].get<std::string>() + ".json");
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::source_dir() / "experiments")) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".json" || name == "suite.json" || name == "stability.json") continue;
    auto r = test::run_shaker("validate '" + e.path().string() + "'" + (unstable.count(name) ? " --allow-unstable" : ""));
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.output.substr(0, 2000);
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(Cli, ValidateNotesABackendThatWouldRefuseAPointItDoesNotRunOn) {
  test::TempDir dir;
  json spec = test::read_json(test::source_dir() / "experiments/baseline.json");
  spec["vibration"] = {{"frequency", 5}, {"gamma", 2.0}};  // Box2D's 2000 steps per cycle: too coarse here
  test::write_json(dir / "s.json", spec);
  auto r = test::run_shaker("validate '" + (dir / "s.json").string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json v = json::parse(r.output);
  ASSERT_TRUE(v["backends"]["box2d"].contains("would_refuse")) << v["backends"]["box2d"].dump();
  EXPECT_EQ(v["backends"]["box2d"]["runs_here"], false);
  spec["backend"] = "box2d";
  test::write_json(dir / "s.json", spec);
  EXPECT_EQ(test::run_shaker("validate '" + (dir / "s.json").string() + "'").exit_code, 2);
}

TEST(Cli, ValidateSummarisesTheDerivedNumbersForPeople) {
  auto r = test::run_shaker("validate '" + (test::source_dir() / "experiments/baseline.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The closed forms of the mean pair (docs: t_c = 35.04 us, e = 0.800), Γ = a (2π f)^2 / g = 1.61,
  // the snapped step and the stable bound's margin.
  for (const char* s : {"35.04 µs mean pair", "pair 0.800", "Γ = 1.61", "14270 steps per cycle", "margin 1.29×",
                        "--json"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  EXPECT_LT(std::count(r.output.begin(), r.output.end(), '\n'), 30);
}

TEST(Cli, ValidateWarnsOfADiameterInMillimetresGivenAsMetres) {
  auto r = test::run_shaker("validate '" + (test::source_dir() / "experiments/baseline.json").string() +
                            "' --set particles.diameter.min=0.9 --set particles.diameter.max=1.1");
  ASSERT_EQ(r.exit_code, 0) << r.output;  // legal: a warning, not an error
  EXPECT_NE(r.output.find("! particles.diameter: a mean diameter of 1 m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you give millimetres as metres?"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("! vibration.amplitude: Γ"), std::string::npos) << r.output;
  auto j = test::run_shaker("validate '" + (test::source_dir() / "experiments/baseline.json").string() +
                            "' --set particles.diameter.min=0.9 --set particles.diameter.max=1.1 --json");
  const json v = json::parse(j.output);
  ASSERT_GE(v["warnings"].size(), 2u);
  EXPECT_EQ(v["warnings"][0]["field"], "particles.diameter");
}

TEST(Cli, ValidateOfASweepGivesOneLinePerPointAndTheTotalCost) {
  auto r = test::run_shaker("validate '" + (test::source_dir() / "experiments/inclined_walls_refine.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("18 sweep points"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  017_contact_model=hertz_mindlin_wall_tilt_deg=4.5_s1: native/hertz_mindlin"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("all points: ~"), std::string::npos);
  EXPECT_NE(r.output.find("both walls leaning 0.5°"), std::string::npos) << r.output;
}

TEST(Cli, OutThatIsAFileIsRefusedBeforeTheRun) {
  test::TempDir dir;
  test::write_json(dir / "spec.json", two_particles());
  std::ofstream(dir / "file") << "x";
  auto r = test::run_shaker("run '" + (dir / "spec.json").string() + "' --quiet --out '" + (dir / "file").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--out: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is not a directory"), std::string::npos) << r.output;
  auto below = test::run_shaker("run '" + (dir / "spec.json").string() + "' --quiet --out '" + (dir / "file" / "sub").string() + "'");
  EXPECT_EQ(below.exit_code, 2) << below.output;
  EXPECT_NE(below.output.find("--out: cannot create the directory"), std::string::npos) << below.output;
  EXPECT_EQ(test::read_text(dir / "file"), "x");
}

TEST(Cli, ShardWithTrailingTextIsRefused) {
  test::TempDir dir;
  json spec = two_particles();
  spec["seeds"] = {1, 2};
  test::write_json(dir / "s.json", spec);
  for (const char* shard : {"0/2x", "1/2/3", "-0/2", " 0/2"}) {
    auto r = test::run_shaker("run '" + (dir / "s.json").string() + "' --dry-run --shard '" + shard + "'");
    EXPECT_EQ(r.exit_code, 2) << shard << ": " << r.output;
    EXPECT_NE(r.output.find("--shard: expected K/N"), std::string::npos) << r.output;
  }
  EXPECT_EQ(test::run_shaker("run '" + (dir / "s.json").string() + "' --dry-run --shard 1/2").exit_code, 0);
}

TEST(Cli, NegativeSeedIsRefused) {
  test::TempDir dir;
  test::write_json(dir / "spec.json", two_particles());
  auto r = test::run_shaker("run '" + (dir / "spec.json").string() + "' --seed -1 --quiet --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--seed"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("1.84467e+19"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Cli, SweptPathLikeStringsWriteOnlyUnderOut) {
  test::TempDir dir;
  json spec = two_particles();
  spec["sweep"] = {{"description", {"../escaped", std::string(300, 'x')}}};
  test::write_json(dir / "s.json", spec);
  auto r = test::run_shaker("run '" + (dir / "s.json").string() + "' --quiet --jobs 1 --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::set<std::string> top;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) top.insert(e.path().filename().string());
  EXPECT_EQ(top, (std::set<std::string>{"out", "s.json"}));
  int records = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "out")) {
    EXPECT_LE(e.path().filename().string().size(), 100u) << e.path();
    records += std::filesystem::exists(e.path() / "result.json");
  }
  EXPECT_EQ(records, 2);
}

}  // namespace
}  // namespace shaker
