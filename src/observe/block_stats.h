#pragma once
// Uncertainty of per-cycle quantities by block averaging (docs/observables.md, "Uncertainty").
//
// The n measured cycles are cut into B = min(10, n) blocks of consecutive cycles whose sizes differ
// by at most one (block b holds cycles [floor(b n / B), floor((b+1) n / B))). Block sums are treated
// as independent; a quantity that is a ratio of sums R = sum(num) / sum(den) (a mean is the ratio to
// the cycle count) gets the linearised block variance
//     se^2 = B / (B - 1) * sum_b (num_b - R den_b)^2 / (sum_b den_b)^2
// and the interval R +- t_{0.975, B-1} se (Student t). With 10 blocks of >= 20 cycles (the default
// 200 measured cycles) the blocks are much longer than the cycle-to-cycle correlation of any of the
// observables, and the fixed block count keeps the t quantile (2.262) and the coverage honest.

#include <limits>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>
#include "util/state_archive.h"

namespace shaker {

inline constexpr int kTargetBlocks = 10;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Which cycles form which block.
class BlockPlan {
 public:
  explicit BlockPlan(long cycles = 0);
  long cycles() const { return n_; }
  int blocks() const { return b_; }
  /// Block of cycle c (0-based), or -1 when c is outside [0, cycles).
  int block_of(long c) const;
  long begin(int b) const { return b * n_ / b_; }
  long end(int b) const { return (b + 1) * n_ / b_; }

  void persist(StateArchive& a) { a("n", n_), a("b", b_); }
 private:
  long n_ = 0;
  int b_ = 0;
};

/// A point estimate with its 95 % interval. Undefined parts are NaN (written as null).
struct Estimate {
  double value = kNaN;
  double se = kNaN;
  double lo = kNaN, hi = kNaN;
  int blocks = 0;    ///< independent blocks behind the interval
  long samples = 0;  ///< cycles (or replicates) used
  bool has_interval() const { return lo == lo && hi == hi; }
  /// 95 % interval excludes zero on the positive / negative side.
  bool above_zero() const { return has_interval() && lo > 0; }
  bool below_zero() const { return has_interval() && hi < 0; }
};

/// Two-sided 95 % Student t quantile t_{0.975, dof} (dof >= 1).
double student_t975(int dof);

/// Ratio of sums from per-block sums (num_b, den_b); blocks with den_b == 0 and num_b == 0 are dropped.
Estimate ratio_of_block_sums(std::span<const double> num, std::span<const double> den);

/// Mean of a per-cycle series; NaN entries (cycles where the quantity does not exist) are skipped
/// and the remaining values are blocked in their order.
Estimate block_mean(std::span<const double> per_cycle);

/// sum(num) / sum(den) of two per-cycle series (entries where either is NaN are skipped).
Estimate block_ratio(std::span<const double> num, std::span<const double> den);

/// Delete-one-block jackknife: `full` from all data, `leave_one_out[b]` without block b.
Estimate jackknife(double full, std::span<const double> leave_one_out);

/// Circular mean of angles in degrees (values NaN skipped), with the interval of the unwrapped
/// values around it; value in [0, 360).
Estimate block_circular_mean_deg(std::span<const double> per_cycle_deg);

/// [lo, hi] or null.
nlohmann::json interval_json(const Estimate& e);
/// The number, or null when it is not finite.
nlohmann::json num(double x);
/// A vector of numbers (non-finite entries as null).
nlohmann::json num_array(std::span<const double> v);

}  // namespace shaker
