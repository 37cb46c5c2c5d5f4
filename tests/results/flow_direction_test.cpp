// The resolved direction of a wall's flow: each call on a constructed band and J.

#include <gtest/gtest.h>

#include "results/flow_direction.h"

namespace shaker::report {
namespace {

Combined reading(double value, double lo, double hi) {
  Combined c;
  c.value = value, c.lo = lo, c.hi = hi, c.seeds = 2;
  return c;
}

TEST(FlowDirection, EachCallFromItsReadings) {
  const Combined j_down = reading(0.3, 0.1, 0.5), j_up = reading(-0.3, -0.5, -0.1);
  EXPECT_EQ(resolved_direction(reading(-0.08, -0.10, -0.06), j_down), "down");
  EXPECT_EQ(resolved_direction(reading(0.05, 0.02, 0.08), j_up), "up");
  // Known to lie within +-0.01 d per cycle: stopped, whatever J says.
  EXPECT_EQ(resolved_direction(reading(0.001, -0.004, 0.006), j_down), "none");
  // Straddling 0 but wider than the stopped band: not resolved.
  EXPECT_EQ(resolved_direction(reading(-0.01, -0.03, 0.01), j_down), "unresolved");
  // The band says down, J says up: not resolved either.
  EXPECT_EQ(resolved_direction(reading(-0.08, -0.10, -0.06), j_up), "unresolved");
  // No interval: no call.
  EXPECT_EQ(resolved_direction(Combined{}, j_down), "n/a");
}

TEST(FlowDirection, WallsCombineToTheirCommonCallOrMixed) {
  WallFlow down{{}, {}, "down"}, none{{}, {}, "none"}, na{{}, {}, "n/a"};
  EXPECT_EQ(point_direction(down, down), "down");
  EXPECT_EQ(point_direction(down, none), "mixed");
  EXPECT_EQ(point_direction(na, none), "none");
}

}  // namespace
}  // namespace shaker::report
