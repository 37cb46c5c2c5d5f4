#pragma once
// A quantity of one scene point on one configuration, combined over its seeds (replicates), and the
// rule that combines them (docs/report.md, "Seeds"). Undefined parts are NaN and print as "n/a".

#include <limits>
#include <vector>

namespace shaker::report {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One seed's reading: the value, its 95 % interval (NaN when the record has none) and the number of
/// measured cycles behind it.
struct SeedSample {
  double value = kNaN, lo = kNaN, hi = kNaN;
  double cycles = 0;
  bool defined() const { return value == value; }
};

/// The combined reading: mean over the seeds that define the quantity, with a 95 % interval.
struct Combined {
  double value = kNaN, lo = kNaN, hi = kNaN;
  int seeds = 0;       ///< seeds that define the value
  double cycles = 0;   ///< measured cycles summed over those seeds
  bool defined() const { return value == value; }
  bool has_interval() const { return lo == lo && hi == hi; }
  double half() const { return has_interval() ? 0.5 * (hi - lo) : kNaN; }
  bool above_zero() const { return has_interval() && lo > 0; }
  bool below_zero() const { return has_interval() && hi < 0; }
};

/// Mean of the seeds with the half-width max(within, between):
///   within  = sqrt(sum h_i^2) / k           (the per-seed intervals of a mean of k independent runs)
///   between = t_{0.975,k-1} s / sqrt(k)     (the seed-to-seed spread; k >= 2)
/// With one seed the run's own interval. When a seed lacks an interval, `within` is undefined and
/// only `between` is used (k >= 2); with one such seed there is no interval.
Combined combine_seeds(const std::vector<SeedSample>& samples);

/// A difference a - b with the combined half-width sqrt(h_a^2 + h_b^2) (independent runs); seeds and
/// cycles are the smaller of the two (the replication behind the weaker reading).
Combined difference(const Combined& a, const Combined& b);

/// Mean of independent readings (e.g. the two walls): value mean, half-width sqrt(sum h^2) / n.
Combined mean_of(const std::vector<Combined>& parts);

/// Two-sided 95 % Student t quantile, dof >= 1.
double t975(int dof);

}  // namespace shaker::report
