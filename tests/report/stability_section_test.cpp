// The report's stability-map section: a directory holding stability.json is read as a map (its case
// runs are not ingested as configurations), and the section shows the counts, the map and the table.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "report/report.h"
#include "report/stability_map.h"
#include "support/test_support.h"

namespace shaker::report {
namespace {

nlohmann::json record(const std::string& name, const std::string& cls) {
  return {{"case", {{"name", name}, {"axis", "friction mu"}, {"value", "10"}, {"backend", "native"}}},
          {"verdict", {{"class", cls}, {"summary", "why " + name}}},
          {"wall_time_s", 1.5}};
}

TEST(StabilitySection, CountsEveryClassAndDrawsOneCellPerCase) {
  nlohmann::json recs = {record("a", "stable"), record("b", "flagged"), record("c", "silently_wrong"), record("d", "refused")};
  EXPECT_EQ(stability_counts_text(recs), "4 case(s): 1 stable, 1 refused, 0 stopped, 1 flagged, 1 silently wrong");
  const std::string svg = stability_map_svg(recs);
  std::size_t cells = 0;
  for (std::size_t at = 0; (at = svg.find("<rect x=", at)) != std::string::npos; ++at) ++cells;
  EXPECT_EQ(cells, 4u + 5u);  // one per case, one per legend entry
  EXPECT_EQ(stability_table(recs).rows.size(), 4u);
}

TEST(StabilitySection, AStabilityDirectoryIsAMapNotRuns) {
  test::TempDir dir;
  const auto map = dir / "stability";
  std::filesystem::create_directories(map / "a" / "run");
  test::write_json(map / "stability.json", {{"spec", "experiments/stability.json"}, {"cases", {record("a", "stable")}}});
  // A case run that must not become a configuration of the report.
  test::write_json(map / "a" / "run" / "result.json", {{"status", "ok"}, {"backend", "native"}});
  ReportSummary s = write_report({map}, dir / "report");
  EXPECT_EQ(s.runs, 0u);
  EXPECT_EQ(s.stability_maps, 1u);
  const std::string md = test::read_text(dir / "report" / "report.md");
  EXPECT_NE(md.find("## Stability map"), std::string::npos);
  EXPECT_NE(md.find("1 case(s): 1 stable"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / "stability_map.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / "stability.csv"));
}

}  // namespace
}  // namespace shaker::report
