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

/// How the seeds were pooled (docs/report.md, "Seeds").
enum class Pooling {
  One,             ///< a single seed: its own interval
  Pooled,          ///< two seeds, no offset found: their cycles pooled (fixed effect)
  RandomEffects,   ///< two seeds with an offset, or three or more: the seed means' spread, t with k - 1 dof
  SpreadOnly,      ///< a seed lacks an interval: the seed means' spread alone
};

/// The combined reading over the seeds that define the quantity, with a 95 % interval.
struct Combined {
  double value = kNaN, lo = kNaN, hi = kNaN;
  int seeds = 0;       ///< seeds that define the value
  double cycles = 0;   ///< measured cycles summed over those seeds
  Pooling pooling = Pooling::One;
  double offset_p = kNaN;  ///< p-value of the test for a between-seed offset (k >= 2)
  bool defined() const { return value == value; }
  bool has_interval() const { return lo == lo && hi == hi; }
  double half() const { return has_interval() ? 0.5 * (hi - lo) : kNaN; }
  bool above_zero() const { return has_interval() && lo > 0; }
  bool below_zero() const { return has_interval() && hi < 0; }
};

/// Significance level of the test for a between-seed offset (a one-way analysis of variance of the
/// seeds' blocks) that decides whether two seeds are pooled.
inline constexpr double kSeedOffsetAlpha = 0.10;

/// Seeds combined as independent replicates of one scene (docs/report.md, "Seeds"). Each seed's
/// standard error is its half-width over t_{0.975, nu_i}, nu_i = min(10, cycles_i) - 1 (its blocks,
/// docs/observables.md §1), its per-cycle variance cycles_i se_i^2.
/// * One seed: its own interval.
/// * Two seeds: tested for an offset (F of the between- over the pooled within-seed variance per
///   cycle, F(1, nu_1 + nu_2)). Without one (p >= 0.10) they are one process: the value is their
///   mean weighted by cycles, the per-cycle variance pooled and divided by all the cycles, t with
///   nu_1 + nu_2 dof, scaled up by sqrt(F) where F > 1; so two agreeing seeds narrow the interval.
///   With one: the random-effects interval below, t = 12.7.
/// * Three or more: random effects (DerSimonian-Laird tau^2, zero unless the seeds scatter more
///   than their errors; Hartung-Knapp variance; t with k - 1 dof), which covers at the nominal
///   rate with or without an offset.
/// A seed without an interval leaves the seed means' spread, t_{0.975,k-1} s / sqrt(k).
Combined combine_seeds(const std::vector<SeedSample>& samples);

/// A difference a - b with the combined half-width sqrt(h_a^2 + h_b^2) (independent runs); seeds and
/// cycles are the smaller of the two (the replication behind the weaker reading).
Combined difference(const Combined& a, const Combined& b);

/// Mean of independent readings (e.g. the two walls): value mean, half-width sqrt(sum h^2) / n.
Combined mean_of(const std::vector<Combined>& parts);

/// Two-sided 95 % Student t quantile, dof >= 1.
double t975(int dof);
/// The same for a real dof > 0 (Satterthwaite's).
double t975_real(double dof);

/// "one seed", "pooled", "random effects", "spread only".
const char* pooling_name(Pooling p);

}  // namespace shaker::report
