// Experiment suites: strict parsing (an unknown key, an unknown experiment or tier names the field),
// a run of a tiny suite that writes every point and timings.tsv and resumes where it stopped, and
// one queue for all the experiments' points, the costliest first.

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "run/suite.h"
#include "support/small_scenes.h"
#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// A two-point sweep of 50 particles, one warm-up and one measured cycle.
json tiny_sweep() {
  json spec = test::small_shaken_bed(50, 8);
  spec["time_step"] = {{"dt", 4e-6}};
  spec["run"] = {{"settle", {{"min_time", 0.02}, {"max_time", 0.05}}}, {"warmup_cycles", 1}, {"measure_cycles", 2}};
  spec["sweep"] = {{"vibration.amplitude_over_d", {0.8, 1.0}}};
  return spec;
}

json tiny_suite() {
  return json::parse(R"({
    "description": "a test suite",
    "experiments": [{"name": "tiny", "tiers": {"quick": {"backend": "native"}}}],
    "tiers": {"full": {}, "quick": {"sets": ["run.measure_cycles=1"]}}
  })");
}

struct SuiteDir {
  test::TempDir dir;
  SuiteDir() { test::write_json(dir / "tiny.json", tiny_sweep()); }
  fs::path file() const { return dir / "suite.json"; }
};

std::string error_path(const json& suite, const fs::path& file) {
  auto e = test::spec_error_of([&] { (void)parse_suite(suite, file); });
  return e ? e->path() : "(no error)";
}

TEST(SuiteParse, ReadsExperimentsAndTiersInOrder) {
  SuiteDir d;
  const Suite s = parse_suite(tiny_suite(), d.file());
  ASSERT_EQ(s.experiments.size(), 1u);
  EXPECT_EQ(s.experiments[0].spec, (d.dir / "tiny.json").lexically_normal());
  EXPECT_EQ(s.experiments[0].tier_backend.at("quick"), "native");
  EXPECT_EQ(find_tier(s, "quick").sets, std::vector<std::string>{"run.measure_cycles=1"});
}

TEST(SuiteParse, UnknownKeyNamesItsPointer) {
  SuiteDir d;
  json s = tiny_suite();
  s["experiments"][0]["allow_unstabel"] = true;
  EXPECT_EQ(error_path(s, d.file()), "/experiments/0/allow_unstabel");
  s = tiny_suite();
  s["tiers"]["quick"]["set"] = json::array();
  EXPECT_EQ(error_path(s, d.file()), "/tiers/quick/set");
  s = tiny_suite();
  s["experimentz"] = 1;
  EXPECT_EQ(error_path(s, d.file()), "/experimentz");
}

TEST(SuiteParse, UnknownExperimentNamesItsEntryAndTheOnlyFlag) {
  SuiteDir d;
  json s = tiny_suite();
  s["experiments"].push_back({{"name", "no_such_experiment"}});
  EXPECT_EQ(error_path(s, d.file()), "/experiments/1/name");
  const Suite ok = parse_suite(tiny_suite(), d.file());
  auto e = test::spec_error_of([&] { (void)select_experiments(ok, "tiny,tinny"); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->path(), "--only");
  EXPECT_NE(std::string(e->what()).find("tinny"), std::string::npos) << e->what();
}

TEST(SuiteParse, BadTierNamesTheFlagOrTheField) {
  SuiteDir d;
  const Suite ok = parse_suite(tiny_suite(), d.file());
  auto e = test::spec_error_of([&] { (void)find_tier(ok, "quik"); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->path(), "--tier");
  EXPECT_NE(std::string(e->what()).find("did you mean \"quick\""), std::string::npos) << e->what();
  json s = tiny_suite();
  s["experiments"][0]["tiers"] = {{"quik", {{"backend", "native"}}}};
  EXPECT_EQ(error_path(s, d.file()), "/experiments/0/tiers/quik");
  s = tiny_suite();
  s["tiers"]["quick"]["sets"] = {"run.measure_cycles"};
  EXPECT_EQ(error_path(s, d.file()), "/tiers/quick/sets/0");
}

TEST(SuiteRun, WritesEveryPointAndTimingsThenResumesSkippingFinishedPoints) {
  SuiteDir d;
  test::write_json(d.file(), tiny_suite());
  const fs::path out = d.dir / "out";
  const std::string cmd = "run '" + d.file().string() + "' --tier quick --jobs 1 --out '" + out.string() + "'";
  auto first = test::run_shaker(cmd + " --no-report");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  std::vector<fs::path> results;
  for (const auto& e : fs::directory_iterator(out / "tiny"))
    if (fs::exists(e.path() / "result.json")) results.push_back(e.path() / "result.json");
  ASSERT_EQ(results.size(), 2u) << first.output;
  EXPECT_EQ(test::read_json(results[0])["spec"]["source"]["run"]["measure_cycles"], 1);  // the tier's override
  const auto written = fs::last_write_time(results[0]);

  auto second = test::run_shaker(cmd);  // resumes, and regenerates the report this time
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("(finished)"), std::string::npos) << second.output;
  EXPECT_EQ(fs::last_write_time(results[0]), written);
  EXPECT_TRUE(fs::exists(out / "report" / "report.md")) << second.output;
  std::ifstream tsv(out / "timings.tsv");
  int lines = 0;
  for (std::string line; std::getline(tsv, line); ++lines) EXPECT_NE(line.find("\ttiny\tall\t"), std::string::npos) << line;
  EXPECT_EQ(lines, 2);
}

TEST(SuiteRun, RunsEveryExperimentsPointsInOneQueueCostliestFirst) {
  // Two experiments in the suite's order: "light" (two 50-particle points) and then "heavy" (one
  // of 60 particles, so costlier by the queue's measure). One job: the order the points ran in is
  // the order of the summary lines. Experiment after experiment would run light's points first.
  SuiteDir d;
  test::write_json(d.dir / "light.json", tiny_sweep());
  json heavy = tiny_sweep();
  heavy["particles"]["count"] = 60;
  heavy["sweep"] = {{"vibration.amplitude_over_d", {0.9}}};
  test::write_json(d.dir / "heavy.json", heavy);
  test::write_json(d.file(), json::parse(R"({
    "description": "two experiments",
    "experiments": [{"name": "light"}, {"name": "heavy"}],
    "tiers": {"full": {}, "quick": {"sets": ["run.measure_cycles=1"]}}
  })"));
  const fs::path out = d.dir / "out";
  auto r = test::run_shaker("run '" + d.file().string() + "' --tier quick --jobs 1 --no-report --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::string> ran;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);)
    for (const fs::path& dir : {out / "light", out / "heavy"})
      for (const auto& e : fs::directory_iterator(dir))
        if (e.is_directory() && e.path().filename().string()[0] != '.' && line.rfind(e.path().filename().string() + ":", 0) == 0)
          ran.push_back(dir.filename().string());
  ASSERT_EQ(ran.size(), 3u) << r.output;
  EXPECT_EQ(ran[0], "heavy") << r.output;
  EXPECT_EQ(ran[1], "light");
  EXPECT_EQ(ran[2], "light");
  // One line per experiment in timings.tsv, each once its last point has ended.
  std::ifstream tsv(out / "timings.tsv");
  std::string text((std::istreambuf_iterator<char>(tsv)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\theavy\tall\t"), std::string::npos) << text;
  EXPECT_NE(text.find("\tlight\tall\t"), std::string::npos) << text;
  EXPECT_LT(text.find("\theavy\t"), text.find("\tlight\t")) << "heavy's only point ended first";
}

TEST(SuiteRun, SuiteFlagsOnASceneSpecAreRefused) {
  SuiteDir d;
  auto r = test::run_shaker("run '" + (d.dir / "tiny.json").string() + "' --tier quick --out '" + (d.dir / "o").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--tier"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace shaker
