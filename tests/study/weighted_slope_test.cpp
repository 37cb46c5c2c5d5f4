// The weighted slope of a trend claim: coverage of its 95 % interval on synthetic lines with a
// known slope, with point errors that are right and with errors that understate the scatter
// (where the Birge ratio must widen it).

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "study/claims/claim_rules.h"

namespace shaker::report {
namespace {

double coverage(int points, double scatter_over_stated, int reps, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> e(0, 1);
  const double slope = 0.7;
  int hit = 0;
  for (int r = 0; r < reps; ++r) {
    std::vector<double> x;
    std::vector<Combined> y;
    for (int i = 0; i < points; ++i) {
      const double xi = 0.5 + i, stated = 0.05 * (1 + 0.3 * i);  // unequal stated errors
      Combined c;
      c.value = 1.0 + slope * xi + scatter_over_stated * stated * e(rng);
      c.lo = c.value - 1.96 * stated, c.hi = c.value + 1.96 * stated;
      x.push_back(xi), y.push_back(c);
    }
    std::string note;
    const Combined s = weighted_slope(x, y, note);
    hit += s.lo <= slope && slope <= s.hi;
  }
  return static_cast<double>(hit) / reps;
}

TEST(WeightedSlope, CoversTheTrueSlopeWhenTheErrorsAreRight) {
  for (int n : {4, 6, 10}) {
    const double c = coverage(n, 1.0, 2000, 10 + n);
    std::printf("%d points, errors right: coverage %.3f\n", n, c);
    EXPECT_GE(c, 0.93) << n;
    EXPECT_LE(c, 0.985) << n;  // the interval only widens when chi2/dof > 1: slightly conservative
  }
}

TEST(WeightedSlope, WidensWhenThePointsScatterMoreThanTheirErrors) {
  // Scatter three times the stated errors (chi2/dof about 9; the J against a/d fit shows ~60):
  // without the Birge ratio the interval would cover about 48 %. With four points (two dof) a draw
  // whose chi2/dof falls below 1 keeps the stated errors, which costs about 2 % of coverage there.
  for (int n : {4, 6, 10}) {
    const double c = coverage(n, 3.0, 4000, 20 + n);
    std::printf("%d points, scatter 3x the errors: coverage %.3f\n", n, c);
    EXPECT_GE(c, n == 4 ? 0.915 : 0.93) << n;
    EXPECT_LE(c, 0.97) << n;
  }
}

}  // namespace
}  // namespace shaker::report
