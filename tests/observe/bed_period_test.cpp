// The bed's period from its phase-0 centre-of-mass heights: a series that alternates by a flight
// height reads period 2, one that repeats up to noise or drifts slowly reads period 1.

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "observe/bed_period.h"

namespace shaker {
namespace {

constexpr double kD = 1e-3;

std::vector<double> series(int n, double alternation, double noise, double drift, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> e(0, noise);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) x[static_cast<std::size_t>(c)] = 0.01 + (c % 2 ? alternation : -alternation) + drift * c + e(rng);
  return x;
}

TEST(ObserveBedPeriod, ABedThatLandsEveryOtherCycleReadsPeriodTwo) {
  // Alternating by +-0.5 d with 0.05 d of noise: the half rms change is the alternation.
  const BedPeriod p = bed_period(series(200, 0.5 * kD, 0.05 * kD, 0, 1), kD);
  EXPECT_EQ(p.period_cycles, 2);
  EXPECT_LT(p.lag1_autocorrelation, -0.9);
  EXPECT_NEAR(p.alternation_over_d, 0.5, 0.02);
  EXPECT_EQ(p.cycles, 199);
}

TEST(ObserveBedPeriod, NoiseAndSlowDriftReadPeriodOne) {
  // Independent noise of 0.2 d: the autocorrelation is near 0, not below -0.5.
  EXPECT_EQ(bed_period(series(200, 0, 0.2 * kD, 0, 2), kD).period_cycles, 1);
  // A compacting bed sinks steadily: strongly positive autocorrelation.
  const BedPeriod drift = bed_period(series(200, 0, 0.01 * kD, -0.002 * kD, 3), kD);
  EXPECT_EQ(drift.period_cycles, 1);
  EXPECT_GT(drift.lag1_autocorrelation, 0.5);
  // A tiny alternation (0.01 d) is below the 0.05 d the call needs, however regular.
  const BedPeriod tiny = bed_period(series(200, 0.01 * kD, 0.0005 * kD, 0, 4), kD);
  EXPECT_LT(tiny.lag1_autocorrelation, -0.5);
  EXPECT_EQ(tiny.period_cycles, 1);
}

TEST(ObserveBedPeriod, MissingCyclesBreakPairsAndTooFewGiveNoNumbers) {
  std::vector<double> x = series(20, 0.5 * kD, 0.01 * kD, 0, 5);
  x[5] = std::nan("");
  const BedPeriod p = bed_period(x, kD);
  EXPECT_EQ(p.cycles, 17);  // 19 pairs less the two that touch cycle 5
  EXPECT_EQ(p.period_cycles, 2);
  EXPECT_TRUE(std::isnan(bed_period(std::vector<double>{1e-3, 2e-3}, kD).lag1_autocorrelation));
}

}  // namespace
}  // namespace shaker
