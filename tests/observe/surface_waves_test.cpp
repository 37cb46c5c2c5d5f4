// Standing waves of the free surface: a pattern across the width that alternates from one cycle
// to the next is called, a rough surface that persists or merely fluctuates is not.

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "observe/surface_waves.h"

namespace shaker {
namespace {

constexpr double kD = 1e-3;
constexpr int kColumns = 25;

/// Surface heights of `cycles` phase-0 frames: a fixed rough profile, a standing wave of the given
/// amplitude (one wavelength over the width) whose sign flips every cycle, and noise.
std::vector<double> surface(long cycles, double wave, double noise, std::uint32_t seed, long flip_every = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> e(0, 1);
  std::vector<double> rough(kColumns);
  for (double& r : rough) r = 0.3 * kD * e(rng);
  std::vector<double> top(static_cast<std::size_t>(cycles) * kColumns);
  for (long c = 0; c < cycles; ++c)
    for (int k = 0; k < kColumns; ++k)
      top[static_cast<std::size_t>(c) * kColumns + k] =
          0.02 + rough[k] + ((c / flip_every) % 2 ? 1 : -1) * wave * std::cos(2 * M_PI * (k + 0.5) / kColumns) + noise * e(rng);
  return top;
}

TEST(ObserveSurfaceWaves, APatternThatFlipsEveryCycleIsAStandingWave) {
  const SurfaceWaves w = surface_waves(surface(200, 1.5 * kD, 0.2 * kD, 1), 200, kColumns, kD);
  EXPECT_TRUE(w.standing_waves);
  EXPECT_LT(w.pattern_correlation.value, -0.8);
  EXPECT_GT(w.pattern_rms_over_d, 0.9);  // cos amplitude 1.5 d: rms 1.06 d
}

TEST(ObserveSurfaceWaves, ARoughOrNoisySurfaceIsNot) {
  // Roughness that persists is removed with the column means; noise alone correlates near 0.
  const SurfaceWaves noisy = surface_waves(surface(200, 0, 0.6 * kD, 2), 200, kColumns, kD);
  EXPECT_FALSE(noisy.standing_waves);
  EXPECT_GT(noisy.pattern_correlation.hi, -0.25);
  // A small alternating ripple (0.2 d) is regular but below the half diameter the call needs.
  const SurfaceWaves ripple = surface_waves(surface(200, 0.2 * kD, 0.01 * kD, 3), 200, kColumns, kD);
  EXPECT_LT(ripple.pattern_correlation.value, -0.8);
  EXPECT_FALSE(ripple.standing_waves);
}

TEST(ObserveSurfaceWaves, APatternThatFlipsEveryOtherCycleIsAWaveAtLagTwo) {
  // Over a bed of period 2 the pattern holds for two cycles and then flips (f/4 waves).
  const std::vector<double> f4 = surface(200, 1.5 * kD, 0.2 * kD, 5, 2);
  EXPECT_FALSE(surface_waves(f4, 200, kColumns, kD, 1).standing_waves);
  const SurfaceWaves w2 = surface_waves(f4, 200, kColumns, kD, 2);
  EXPECT_TRUE(w2.standing_waves);
  EXPECT_LT(w2.pattern_correlation.value, -0.8);
}

TEST(ObserveSurfaceWaves, EmptyColumnsAreLeftOut) {
  std::vector<double> top = surface(100, 1.5 * kD, 0.2 * kD, 4);
  for (long c = 0; c < 100; c += 3) top[static_cast<std::size_t>(c) * kColumns + 7] = std::nan("");
  EXPECT_TRUE(surface_waves(top, 100, kColumns, kD).standing_waves);
  EXPECT_FALSE(surface_waves(top, 1, kColumns, kD).standing_waves);
}

}  // namespace
}  // namespace shaker
