// Seeds pooled as replicates of one scene: coverage of the pooled 95 % interval on synthetic runs
// with a known mean (AR(1)-correlated cycles, each run's interval by blocks as the observers make
// it), with and without a between-seed offset, for 1, 2, 3 and 6 seeds; and the rule's cases.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "observe/block_stats.h"
#include "results/combined.h"

namespace shaker::report {
namespace {

constexpr double kTruth = 3.0;

/// One synthetic run: n cycles of an AR(1) series (unit innovations) around mean + offset, read
/// as a record would give it (value, block interval, cycles).
SeedSample synthetic_run(std::mt19937& rng, int n, double phi, double offset) {
  std::normal_distribution<double> e(0, 1);
  std::vector<double> x(static_cast<std::size_t>(n));
  double v = e(rng) / std::sqrt(1 - phi * phi);
  for (int c = 0; c < n; ++c) v = phi * v + e(rng), x[static_cast<std::size_t>(c)] = kTruth + offset + v;
  const Estimate est = block_mean(x);
  return {est.value, est.lo, est.hi, static_cast<double>(n)};
}

struct Case {
  std::vector<int> cycles;  ///< one entry a seed
  double phi;
  double tau_in_se;  ///< between-seed offset sd, in units of one seed's standard error (n = cycles[0])
};

struct Tally {
  double coverage = 0, pooled_fraction = 0, median_half = 0;
};

Tally run_case(const Case& cs, int reps, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> z(0, 1);
  // The standard error of an AR(1) mean: sigma_x^2 (1 + phi) / (1 - phi) / n, sigma_x^2 = 1 / (1 - phi^2).
  const double se = std::sqrt(1 / (1 - cs.phi) / (1 - cs.phi) / cs.cycles[0]);
  Tally t;
  std::vector<double> halves;
  for (int r = 0; r < reps; ++r) {
    std::vector<SeedSample> seeds;
    for (int n : cs.cycles) seeds.push_back(synthetic_run(rng, n, cs.phi, cs.tau_in_se * se * z(rng)));
    const Combined c = combine_seeds(seeds);
    t.coverage += c.lo <= kTruth && kTruth <= c.hi;
    t.pooled_fraction += c.pooling == Pooling::Pooled;
    halves.push_back(c.half());
  }
  t.coverage /= reps, t.pooled_fraction /= reps;
  std::nth_element(halves.begin(), halves.begin() + reps / 2, halves.end());
  t.median_half = halves[static_cast<std::size_t>(reps / 2)];
  return t;
}

std::string name_of(const Case& cs) {
  std::string s = std::to_string(cs.cycles.size()) + " seed(s) x";
  for (int n : cs.cycles) s += " " + std::to_string(n);
  char b[80];
  std::snprintf(b, sizeof b, " cycles, phi %.1f, tau %.1f se", cs.phi, cs.tau_in_se);
  return s + b;
}

// 1000 replicates a case: the binomial standard error of a 95 % coverage is 0.7 %; the band the
// rule must meet is 93-97 % (docs/report.md, "Seeds").
constexpr int kReps = 1000;

void expect_in_band(const std::vector<Case>& cases, std::uint32_t seed, double lo = 0.93, double hi = 0.97) {
  for (const Case& cs : cases) {
    const Tally t = run_case(cs, kReps, seed++);
    std::printf("%-50s coverage %.3f, pooled %.2f, median half-width %.4f\n", name_of(cs).c_str(), t.coverage,
                t.pooled_fraction, t.median_half);
    EXPECT_GE(t.coverage, lo) << name_of(cs);
    EXPECT_LE(t.coverage, hi) << name_of(cs);
  }
}

TEST(SeedPooling, CoversTheTruthWithoutABetweenSeedOffset) {
  // 1, 2, 3 and 6 seeds; 8 blocks of 1 cycle to 10 blocks of 20; cycles correlated (phi 0.5, an
  // integrated correlation time of 3 cycles) where the blocks are long enough for it.
  expect_in_band({{{200}, 0.5, 0}, {{200, 200}, 0.5, 0}, {{200, 200, 200}, 0.5, 0}, {{200, 200, 200, 200, 200, 200}, 0.5, 0},
                  {{40, 40}, 0.2, 0}, {{40, 40, 40}, 0.2, 0}, {{8, 8}, 0.0, 0}, {{8, 8, 8}, 0.0, 0},
                  {{200, 40, 40}, 0.2, 0}, {{80, 80, 80, 80, 80, 80}, 0.2, 0}},
                 11);
}

TEST(SeedPooling, TwoAgreeingSeedsNarrowTheIntervalOfOne) {
  // Without an offset two seeds of 200 cycles give about 1/sqrt(2) of one seed's half-width (the
  // rule before pooling took t(1) = 12.7 times the seeds' spread and widened it).
  const Tally one = run_case({{200}, 0.5, 0}, kReps, 31), two = run_case({{200, 200}, 0.5, 0}, kReps, 32);
  EXPECT_LT(two.median_half, 0.8 * one.median_half);
  EXPECT_GT(two.pooled_fraction, 0.85);
}

TEST(SeedPooling, CoversTheTruthWithABetweenSeedOffsetFromThreeSeeds) {
  // A persistent offset per seed (a packing that the run does not forget) of one to five times a
  // seed's own standard error: from three seeds on the interval follows the seeds' spread.
  expect_in_band({{{200, 200, 200}, 0.5, 1}, {{200, 200, 200}, 0.5, 3}, {{200, 200, 200}, 0.5, 5},
                  {{200, 200, 200, 200, 200, 200}, 0.5, 1}, {{200, 200, 200, 200, 200, 200}, 0.5, 3},
                  {{40, 40, 40}, 0.2, 3}, {{40, 40, 40, 40, 40, 40}, 0.2, 3}},
                 41);
}

TEST(SeedPooling, TwoSeedsWithAnOffsetCoverLessAsTheDocsState) {
  // Two seeds cannot measure an offset: when the test misses it (their means happen to agree) the
  // pooled interval is too narrow. The coverage docs/report.md states, measured here: about 0.88
  // at an offset of one standard error, 0.79-0.83 at three to five.
  const std::vector<Case> cases = {{{200, 200}, 0.5, 1}, {{200, 200}, 0.5, 3}, {{200, 200}, 0.5, 5}};
  std::uint32_t seed = 51;
  for (const Case& cs : cases) {
    const Tally t = run_case(cs, kReps, seed++);
    std::printf("%-50s coverage %.3f, pooled %.2f, median half-width %.4f\n", name_of(cs).c_str(), t.coverage,
                t.pooled_fraction, t.median_half);
    EXPECT_GE(t.coverage, 0.75) << name_of(cs);
    EXPECT_LT(t.coverage, 0.93) << name_of(cs) << ": better than stated; update docs/report.md";
  }
}

TEST(SeedPooling, RuleCases) {
  // One seed: its own interval.
  const Combined one = combine_seeds({{2.0, 1.5, 2.7, 100}});
  EXPECT_DOUBLE_EQ(one.lo, 1.5);
  EXPECT_DOUBLE_EQ(one.hi, 2.7);
  EXPECT_EQ(one.pooling, Pooling::One);
  // Two agreeing seeds of equal length: pooled, t of 18 dof on the pooled per-cycle variance.
  const double se = 0.3 / student_t975(9);
  const Combined close = combine_seeds({{1.00, 0.7, 1.3, 100}, {1.02, 0.72, 1.32, 100}});
  EXPECT_EQ(close.pooling, Pooling::Pooled);
  EXPECT_NEAR(close.value, 1.01, 1e-12);
  EXPECT_NEAR(close.half(), t975_real(18) * se / std::sqrt(2.0), 1e-6);
  EXPECT_EQ(close.seeds, 2);
  EXPECT_DOUBLE_EQ(close.cycles, 200);
  // Two seeds far apart against their errors: the offset is found, t(1) = 12.7 on their spread.
  const Combined apart = combine_seeds({{1, 0.99, 1.01, 100}, {2, 1.99, 2.01, 100}});
  EXPECT_EQ(apart.pooling, Pooling::RandomEffects);
  EXPECT_LT(apart.offset_p, kSeedOffsetAlpha);
  EXPECT_NEAR(apart.half(), 12.706 * 0.5, 1e-2);
  // Three seeds: random effects; tau^2 = 0 where they scatter less than their errors, and the
  // Hartung-Knapp variance sum w (x - mean)^2 / ((k - 1) sum w) with t(2).
  const Combined three = combine_seeds({{1.00, 0.7, 1.3, 100}, {1.01, 0.71, 1.31, 100}, {0.99, 0.69, 1.29, 100}});
  EXPECT_EQ(three.pooling, Pooling::RandomEffects);
  EXPECT_NEAR(three.value, 1.0, 1e-12);
  EXPECT_NEAR(three.half(), 4.30265 * std::sqrt(0.0002 / 6), 1e-6);
  // Three seeds that disagree: at least the seeds' spread t(2) s / sqrt(3) (equal weights).
  const Combined spread = combine_seeds({{1, 0.99, 1.01, 100}, {2, 1.99, 2.01, 100}, {3, 2.99, 3.01, 100}});
  EXPECT_NEAR(spread.value, 2.0, 1e-9);
  EXPECT_NEAR(spread.half(), 4.30265 / std::sqrt(3.0), 1e-3);
  // Cycles weight the pool: an 800-cycle seed counts four times a 200-cycle one.
  const Combined weighted = combine_seeds({{1.0, 0.9, 1.1, 800}, {1.05, 0.85, 1.25, 200}});
  EXPECT_EQ(weighted.pooling, Pooling::Pooled);
  EXPECT_NEAR(weighted.value, (4 * 1.0 + 1.05) / 5, 1e-12);
  // A seed without an interval leaves the seeds' spread.
  const Combined partial = combine_seeds({{kNaN, kNaN, kNaN, 100}, {1, kNaN, kNaN, 100}, {1, kNaN, kNaN, 100}});
  EXPECT_EQ(partial.seeds, 2);
  EXPECT_EQ(partial.pooling, Pooling::SpreadOnly);
  EXPECT_DOUBLE_EQ(partial.half(), 0);
  EXPECT_FALSE(combine_seeds({}).defined());
}

TEST(SeedPooling, TwoSeedsThatBothReadDownPoolToDown) {
  // The report's case: two 40-cycle seeds of one scene, each interval below 0 (the rule before
  // pooling gave t(1) = 12.7 times their spread and called the wall "none").
  const Combined c = combine_seeds({{-0.07, -0.12, -0.02, 40}, {-0.09, -0.14, -0.04, 40}});
  EXPECT_EQ(c.pooling, Pooling::Pooled);
  EXPECT_TRUE(c.below_zero());
  EXPECT_LT(c.half(), 0.05);
}

}  // namespace
}  // namespace shaker::report
