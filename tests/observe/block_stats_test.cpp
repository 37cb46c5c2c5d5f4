// Block-averaging intervals: the partition, the t quantile, and coverage at the nominal rate.

#include <random>

#include <gtest/gtest.h>

#include "observe/block_stats.h"

namespace shaker {
namespace {

TEST(ObserveBlockStats, PlanCutsConsecutiveCyclesIntoTenNearlyEqualBlocks) {
  for (long n : {1L, 7L, 10L, 23L, 200L, 1001L}) {
    BlockPlan p(n);
    EXPECT_EQ(p.blocks(), std::min<long>(10, n));
    long prev_block = 0;
    for (long c = 0; c < n; ++c) {
      const int b = p.block_of(c);
      ASSERT_GE(b, prev_block) << n << " " << c;
      ASSERT_LE(b, prev_block + 1);
      ASSERT_GE(c, p.begin(b));
      ASSERT_LT(c, p.end(b));
      prev_block = b;
    }
    for (int b = 0; b < p.blocks(); ++b) EXPECT_LE(std::abs((p.end(b) - p.begin(b)) - n / p.blocks()), 1);
    EXPECT_EQ(p.block_of(-1), -1);
    EXPECT_EQ(p.block_of(n), -1);
  }
}

TEST(ObserveBlockStats, StudentQuantileMatchesTables) {
  EXPECT_NEAR(student_t975(1), 12.706, 1e-3);
  EXPECT_NEAR(student_t975(9), 2.262, 1e-3);
  EXPECT_NEAR(student_t975(30), 2.042, 1e-3);
  EXPECT_NEAR(student_t975(31), 2.0395, 1e-3);
  EXPECT_NEAR(student_t975(60), 2.0003, 1e-3);
  EXPECT_NEAR(student_t975(120), 1.9799, 1e-3);
  EXPECT_NEAR(student_t975(100000), 1.95998, 1e-4);
}

double coverage(double phi, int reps, int n, std::uint32_t seed) {
  // AR(1) series x_c = phi x_{c-1} + e_c with unit innovations around the true mean 3.
  std::mt19937 rng(seed);
  std::normal_distribution<double> e(0, 1);
  int hit = 0;
  std::vector<double> x(n);
  for (int r = 0; r < reps; ++r) {
    double v = e(rng) / std::sqrt(1 - phi * phi);
    for (int c = 0; c < n; ++c) v = phi * v + e(rng), x[c] = 3 + v;
    const Estimate est = block_mean(x);
    hit += est.lo <= 3 && 3 <= est.hi;
  }
  return static_cast<double>(hit) / reps;
}

TEST(ObserveBlockStats, IntervalOfIidDataCoversTheTruthAtTheNominalRate) {
  // 2000 replicates: the binomial standard error of the coverage is 0.005.
  EXPECT_NEAR(coverage(0.0, 2000, 200, 1), 0.95, 0.02);
}

TEST(ObserveBlockStats, IntervalOfCorrelatedDataStaysNearNominal) {
  // Integrated correlation time 3 cycles, blocks of 20 cycles: coverage stays close to 95 % (an
  // iid standard error would be sqrt(3) too small here and cover only ~74 %).
  EXPECT_NEAR(coverage(0.5, 2000, 200, 2), 0.95, 0.03);
}

TEST(ObserveBlockStats, RatioAndMissingValues) {
  // Ratio of sums, not mean of ratios.
  std::vector<double> nums = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  std::vector<double> den = {2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 14};
  const Estimate r = block_ratio(nums, den);
  EXPECT_NEAR(r.value, 78.0 / 36.0, 1e-12);
  ASSERT_TRUE(r.has_interval());
  EXPECT_LT(r.lo, r.value);
  // NaN cycles are skipped.
  std::vector<double> gaps = {1, kNaN, 3, kNaN, 5};
  const Estimate m = block_mean(gaps);
  EXPECT_DOUBLE_EQ(m.value, 3);
  EXPECT_EQ(m.samples, 3);
  EXPECT_EQ(m.blocks, 3);
  // Too few values: a value but no interval.
  std::vector<double> one = {2.5};
  EXPECT_DOUBLE_EQ(block_mean(one).value, 2.5);
  EXPECT_FALSE(block_mean(one).has_interval());
  EXPECT_TRUE(interval_json(block_mean(one)).is_null());
  EXPECT_TRUE(num(kNaN).is_null());
}

TEST(ObserveBlockStats, CircularMeanWrapsAroundZero) {
  std::vector<double> a = {350, 10, 355, 5, 359, 1, 352, 8, 357, 3, 354, 6};
  const Estimate e = block_circular_mean_deg(a);
  EXPECT_TRUE(e.value < 0.5 || e.value > 359.5) << e.value;
  EXPECT_LT(e.hi - e.lo, 10);
}

TEST(ObserveBlockStats, JackknifeOfTheMeanEqualsTheStandardError) {
  // For the mean, the delete-one-block jackknife reproduces sd / sqrt(B).
  std::vector<double> blocks = {1, 4, 2, 8, 5, 7, 3, 6, 9, 5};
  double mean = 0;
  for (double b : blocks) mean += b;
  mean /= blocks.size();
  std::vector<double> loo;
  for (double b : blocks) loo.push_back((mean * blocks.size() - b) / (blocks.size() - 1));
  double ss = 0;
  for (double b : blocks) ss += (b - mean) * (b - mean);
  const double se = std::sqrt(ss / (blocks.size() - 1) / blocks.size());
  const Estimate j = jackknife(mean, loo);
  EXPECT_NEAR(j.se, se, 1e-12);
  EXPECT_NEAR(j.hi - j.value, student_t975(9) * se, 1e-12);
}

}  // namespace
}  // namespace shaker
