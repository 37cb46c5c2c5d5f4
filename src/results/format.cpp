#include "results/format.h"

#include <cmath>
#include <cstdio>

#include "util/number_format.h"

namespace shaker::report {

std::string fmt(double x) { return format_finite(x, "%.3g"); }

std::string fmt_interval(const Combined& c) {
  if (!c.defined()) return "n/a";
  if (!c.has_interval()) return fmt(c.value) + " [n/a]";
  return fmt(c.value) + " [" + fmt(c.lo) + ", " + fmt(c.hi) + "]";
}

std::string fmt_difference(const Combined& d) {
  if (!d.defined()) return "n/a";
  std::string s = "Δ " + format_number(d.value, "%+.3g");
  if (!d.has_interval()) return s + " ± n/a";
  s += " ± " + fmt(d.half());
  if (d.above_zero() || d.below_zero()) s += " ✱";
  return s;
}

std::string csv_num(double x) { return format_finite(x, "%.10g", ""); }

std::string fmt_coverage(int seeds, double cycles) {
  char b[64];
  std::snprintf(b, sizeof b, "%d seed%s, %.0f cycles", seeds, seeds == 1 ? "" : "s", cycles);
  return b;
}

std::string significance(const Combined& d) {
  if (!d.defined() || !d.has_interval()) return "n/a";
  return d.above_zero() || d.below_zero() ? "yes" : "no";
}

}  // namespace shaker::report
