// A cell's w and h count only where its wall's pooled flow is resolved (docs/report.md, "Seeds"):
// a seed whose J happened to locate a cell at a wall without a resolved flow gives no geometry.

#include <cmath>

#include <gtest/gtest.h>

#include "report/fake_runs.h"
#include "results/point_values.h"
#include "results/result_set.h"

namespace shaker::report {
namespace {

namespace fx = test::report_fixture;

TEST(CellGeometry, ACellCountsOnlyWhereItsWallsFlowIsResolved) {
  test::TempDir dir;
  for (int seed : {1, 2}) {
    fx::FakeRun still;  // the band known to lie within +-0.01 d/cycle: stopped, though J "located" a cell
    still.seed = seed;
    still.band = 0.001, still.band_half = 0.004;
    still.direction = "down";
    still.w = 22;
    still.write(dir / "still" / std::to_string(seed));
    fx::FakeRun flow;  // a resolved downward flow at another scene
    flow.spec = fx::table1_spec();
    flow.seed = seed;
    flow.band = -0.09, flow.band_half = 0.02;
    flow.J = 0.3;
    flow.w = 5 + seed;
    flow.write(dir / "flow" / std::to_string(seed));
  }
  const ResultSet rs = load_result_set({dir.path()}, {});
  ASSERT_EQ(rs.points.size(), 2u);
  int checked = 0;
  for (int p = 0; p < 2; ++p) {
    const Combined w = cell_quantity(rs, 0, p, Wall::Left, "w_over_d");
    if (rs.points[static_cast<std::size_t>(p)].facts.W_over_d == 50) {
      ASSERT_TRUE(w.defined());
      EXPECT_NEAR(w.value, 6.5, 1e-12);  // both seeds, pooled
      EXPECT_EQ(w.seeds, 2);
    } else {
      EXPECT_FALSE(w.defined()) << w.value;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

}  // namespace
}  // namespace shaker::report
