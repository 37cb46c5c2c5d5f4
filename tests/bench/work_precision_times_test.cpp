// The work-precision timing table (DIR/bench_times.json) on a tiny synthetic experiment directory:
// the schema the report reads (src/report/work_precision_runs.cpp), points that did not finish
// skipped, resumed without re-timing, re-timed with force.

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "bench/work_precision_times.h"
#include "report/fake_runs.h"
#include "results/result_set.h"
#include "study/work_precision/runs.h"
#include "support/small_scenes.h"
#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// A point directory as `shaker run` leaves it, reduced to what the timing writer reads.
void write_point(const fs::path& dir, const std::string& status) {
  json src = test::small_shaken_bed(50, 8);
  src["time_step"] = {{"dt", 4e-6}};  // 12 500 steps per cycle at 20 Hz
  src["run"]["settle"] = {{"min_time", 0.02}, {"max_time", 0.05}};
  src["seeds"] = {1};  // a family key: dropped before benching
  fs::create_directories(dir);
  test::write_json(dir / "result.json",
                   {{"backend", "native"}, {"status", status}, {"steps_per_cycle", 12500}, {"spec", {{"source", src}}}});
}

TEST(WorkPrecisionTimes, WritesTheSchemaTheReportReadsAndResumes) {
  test::TempDir tmp;
  const fs::path dir = tmp / "work_precision";
  write_point(dir / "000_native", "ok");
  write_point(dir / "001_native", "unstable");
  write_point(dir / "report" / "x", "ok");  // a report folder is not a point
  WorkPrecisionTimesOptions o;
  o.cycles = 1;
  o.repeats = 1;
  auto r = write_work_precision_times(dir, backend_table(), o);
  EXPECT_EQ(r.benched, 1);
  EXPECT_EQ(r.skipped, 1);
  const json doc = test::read_json(dir / "bench_times.json");
  EXPECT_TRUE(doc["generator"].is_string());
  EXPECT_TRUE(doc["definition"].is_string());
  ASSERT_EQ(doc["points"].size(), 1u);
  const json& e = doc["points"]["000_native"];
  EXPECT_EQ(e["backend"], "native");
  EXPECT_GT(e["s_per_simulated_cycle"].get<double>(), 0);
  EXPECT_EQ(e["steps_per_cycle"], 12500);
  EXPECT_DOUBLE_EQ(e["dt_s"].get<double>(), 4e-6);
  EXPECT_EQ(e["particles"], 50);
  EXPECT_EQ(e["cycles_per_repeat"], 1);
  EXPECT_EQ(e["repeats"], 1);
  EXPECT_TRUE(e["load_average"].is_array());
  EXPECT_TRUE(e["measured_at"].is_string());
  EXPECT_DOUBLE_EQ(e["bench"]["s_per_simulated_cycle"].get<double>(), e["s_per_simulated_cycle"].get<double>());
  EXPECT_GT(e["bench"]["contacts_per_particle_step"].get<double>(), 0);

  auto again = write_work_precision_times(dir, backend_table(), o);
  EXPECT_EQ(again.benched, 0);
  EXPECT_EQ(again.kept, 1);
  EXPECT_EQ(test::read_json(dir / "bench_times.json"), doc);

  o.force = true;
  EXPECT_EQ(write_work_precision_times(dir, backend_table(), o).benched, 1);
}

TEST(WorkPrecisionTimes, TheReportTakesTheWrittenTimesAsBenchTimes) {
  test::TempDir tmp;
  const fs::path dir = tmp / "work_precision";
  test::report_fixture::FakeWpRun benched, unfinished;
  unfinished.fraction = 0.05;
  benched.write(dir / "a");
  unfinished.write(dir / "b");
  // Point a's scene made tiny so that benching it is quick; b did not finish and is not benched.
  json a = test::read_json(dir / "a" / "result.json");
  a["spec"]["source"]["particles"]["count"] = 50;
  a["spec"]["source"]["container"]["width_over_d"] = 8;
  a["spec"]["source"]["run"]["settle"] = {{"min_time", 0.02}, {"max_time", 0.05}};
  test::write_json(dir / "a" / "result.json", a);
  json b = test::read_json(dir / "b" / "result.json");
  b["status"] = "unstable";
  test::write_json(dir / "b" / "result.json", b);
  WorkPrecisionTimesOptions o;
  o.cycles = 1;
  o.repeats = 1;
  ASSERT_EQ(write_work_precision_times(dir, backend_table(), o).benched, 1);
  // The record's steps per cycle are the bench's (the report uses an entry only when they agree).
  const json entry = test::read_json(dir / "bench_times.json")["points"]["a"];
  a["steps_per_cycle"] = entry["steps_per_cycle"];
  test::write_json(dir / "a" / "result.json", a);
  b["status"] = "ok";
  test::write_json(dir / "b" / "result.json", b);

  const report::ResultSet rs = report::load_result_set({tmp.path()}, tmp / "report");
  const report::WpSet set = report::work_precision_runs(rs);
  ASSERT_EQ(set.runs.size(), 2u);
  for (const auto& w : set.runs) {
    if (w.rec->dir().filename() == "a") {
      EXPECT_DOUBLE_EQ(w.s_per_cycle, entry["s_per_simulated_cycle"].get<double>());
      EXPECT_EQ(w.time_source.rfind("bench (load ", 0), 0u) << w.time_source;
    } else {
      EXPECT_EQ(w.time_source, "run wall time (loaded machine)");
    }
  }
}

TEST(WorkPrecisionTimes, MissingDirectoryNamesTheFlag) {
  test::TempDir tmp;
  auto e = test::spec_error_of([&] { (void)write_work_precision_times(tmp / "nope", backend_table(), {}); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->path(), "--work-precision");
}

}  // namespace
}  // namespace shaker
