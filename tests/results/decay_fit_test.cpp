// The decay fit against curves whose parameters are known: exact points give the parameters back,
// noisy points give intervals that hold them, a sign change of the level gives the zero crossing,
// and a curve with no decay in the range is not fitted.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "results/decay_fit.h"

namespace shaker::report {
namespace {

std::vector<double> leans() { return {0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 10, 15, 20}; }

std::vector<DecayFitPoint> curve(double y0, double tau, double c, double sigma, unsigned noise_seed = 0) {
  std::mt19937_64 rng(noise_seed);
  std::normal_distribution<double> z(0, 1);
  std::vector<DecayFitPoint> p;
  for (double x : leans()) {
    double y = c + (y0 - c) * std::exp(-x / tau);
    if (noise_seed) y += sigma * z(rng);
    p.push_back({x, y, sigma});
  }
  return p;
}

// Closed form: c + (y0 - c) exp(-x/tau) = f y0  =>  x = tau ln((y0 - c) / (f y0 - c)).
double tenth(double y0, double tau, double c) { return tau * std::log((y0 - c) / (0.1 * y0 - c)); }

TEST(DecayFit, ExactPointsGiveTheCurvesParametersBack) {
  const DecayFit f = fit_decay(curve(-0.09, 1.3, -0.004, 0.002));
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.tau.value, 1.3, 1e-3);
  EXPECT_NEAR(f.y0.value, -0.09, 1e-6);
  EXPECT_NEAR(f.asymptote.value, -0.004, 1e-6);
  EXPECT_NEAR(f.level_crossing.value, tenth(-0.09, 1.3, -0.004), 2e-3);
  EXPECT_TRUE(std::isnan(f.zero_crossing.value));  // the level keeps the flow's sign: no reversal
  EXPECT_LT(f.chi2_per_dof, 1e-6);
  EXPECT_EQ(f.points, 14);
}

TEST(DecayFit, NoisyPointsGiveIntervalsThatHoldTheTrueCurve) {
  const double y0 = -0.09, tau = 1.3, c = -0.004;
  int covered = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const DecayFit f = fit_decay(curve(y0, tau, c, 0.004, seed), {0.1, 400, seed});
    ASSERT_TRUE(f.ok) << seed;
    if (!std::isnan(f.level_crossing.value)) {  // a replica may level off above a tenth
      EXPECT_LE(f.level_crossing.lo, f.level_crossing.value);
      EXPECT_GE(f.level_crossing.hi, f.level_crossing.value);
    }
    covered += f.level_crossing.lo <= tenth(y0, tau, c) && tenth(y0, tau, c) <= f.level_crossing.hi;
  }
  // A 95 % interval holds the truth in most of 20 noisy replicas (17 or more with probability 0.98).
  EXPECT_GE(covered, 17);
}

TEST(DecayFit, TheSameInputGivesTheSameIntervals) {
  const auto p = curve(-0.09, 1.3, -0.004, 0.006, 7);
  const DecayFit a = fit_decay(p), b = fit_decay(p);
  EXPECT_EQ(a.level_crossing.lo, b.level_crossing.lo);
  EXPECT_EQ(a.level_crossing.hi, b.level_crossing.hi);
  EXPECT_EQ(a.tau.lo, b.tau.lo);
}

TEST(DecayFit, ALevelOfTheOppositeSignIsAReversalAtTheZeroCrossing) {
  const double y0 = -0.09, tau = 2.0, c = 0.02;
  const DecayFit f = fit_decay(curve(y0, tau, c, 0.002));
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.zero_crossing.value, tau * std::log((y0 - c) / -c), 1e-2);
  EXPECT_GT(f.asymptote.lo, 0);
}

TEST(DecayFit, AFlowThatLevelsOffAboveATenthHasNoCrossing) {
  const DecayFit f = fit_decay(curve(-0.09, 1.0, -0.03, 0.002));
  ASSERT_TRUE(f.ok);
  EXPECT_TRUE(std::isnan(f.level_crossing.value));
  EXPECT_TRUE(std::isinf(f.level_crossing.hi));
}

TEST(DecayFit, AStraightLineOrTooFewPointsIsNotFitted) {
  std::vector<DecayFitPoint> line;
  for (double x : leans()) line.push_back({x, -0.09 + 0.001 * x, 0.0001});
  EXPECT_FALSE(fit_decay(line).ok);
  EXPECT_FALSE(fit_decay({{0, -0.09, 0.01}, {1, -0.05, 0.01}, {2, -0.02, 0.01}}).ok);
  // Points without an error do not count.
  EXPECT_EQ(fit_decay({{0, -0.09, kNaN}, {1, -0.05, 0}, {2, -0.02, 0.01}}).points, 1);
}

}  // namespace
}  // namespace shaker::report
