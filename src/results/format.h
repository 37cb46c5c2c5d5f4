#pragma once
// Number formatting for the report's tables: 3 significant digits, "n/a" for undefined numbers.

#include <string>

#include "results/combined.h"

namespace shaker::report {

/// %.3g, or "n/a" when not finite.
std::string fmt(double x);
/// "value [lo, hi]", "value [n/a]" without an interval, "n/a" when undefined.
std::string fmt_interval(const Combined& c);
/// "+d ± h" (a difference), with " ✱" when the interval excludes zero.
std::string fmt_difference(const Combined& d);
/// Number for CSV files (10 significant digits; empty when not finite).
std::string csv_num(double x);
/// "k seeds, n cycles" (seed count and cycles of a combined reading).
std::string fmt_coverage(int seeds, double cycles);

/// Significance of a difference: "yes" (interval excludes 0), "no", or "n/a" without an interval.
std::string significance(const Combined& d);

}  // namespace shaker::report
