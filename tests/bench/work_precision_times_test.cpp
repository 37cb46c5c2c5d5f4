// The work-precision timing table (DIR/bench_times.json) on a tiny synthetic experiment directory:
// the schema the report reads (src/report/work_precision_runs.cpp), points that did not finish
// skipped, resumed without re-timing, re-timed with force.

#include <gtest/gtest.h>

#include "app/backend_table.h"
#include "bench/work_precision_times.h"
#include "support/small_scenes.h"
#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// A point directory as `shaker run` leaves it, reduced to what the timing writer reads.
void write_point(const fs::path& dir, const std::string& status) {
  json src = test::small_shaken_bed(50, 8);
  src["time_step"] = {{"dt", 5e-6}};  // 10 000 steps per cycle at 20 Hz
  src["run"]["settle"] = {{"min_time", 0.02}, {"max_time", 0.05}};
  src["seeds"] = {1};  // a family key: dropped before benching
  fs::create_directories(dir);
  test::write_json(dir / "result.json",
                   {{"backend", "native"}, {"status", status}, {"steps_per_cycle", 10000}, {"spec", {{"source", src}}}});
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
  EXPECT_EQ(e["steps_per_cycle"], 10000);
  EXPECT_DOUBLE_EQ(e["dt_s"].get<double>(), 5e-6);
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

TEST(WorkPrecisionTimes, MissingDirectoryNamesTheFlag) {
  test::TempDir tmp;
  auto e = test::spec_error_of([&] { (void)write_work_precision_times(tmp / "nope", backend_table(), {}); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->path(), "--work-precision");
}

}  // namespace
}  // namespace shaker
