#include "observe/bed_period.h"

#include <cmath>
#include <limits>

namespace shaker {

BedPeriod bed_period(std::span<const double> x, double d) {
  BedPeriod out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  long n = 0;
  for (double v : x)
    if (std::isfinite(v)) sum += v, ++n;
  if (n < 3 || !(d > 0)) {
    out.lag1_autocorrelation = nan, out.alternation_over_d = nan;
    return out;
  }
  const double mean = sum / n;
  double var = 0, lag = 0, change = 0;
  long pairs = 0;
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (!std::isfinite(x[c])) continue;
    var += (x[c] - mean) * (x[c] - mean);
    if (c + 1 < x.size() && std::isfinite(x[c + 1])) {
      lag += (x[c] - mean) * (x[c + 1] - mean);
      change += (x[c + 1] - x[c]) * (x[c + 1] - x[c]);
      ++pairs;
    }
  }
  out.cycles = pairs;
  if (pairs == 0) {
    out.lag1_autocorrelation = nan, out.alternation_over_d = nan;
    return out;
  }
  // Normalised per pair and per value, so that missing cycles do not bias the coefficient.
  out.lag1_autocorrelation = var > 0 ? (lag / pairs) / (var / n) : 0;
  out.alternation_over_d = 0.5 * std::sqrt(change / pairs) / d;
  out.period_cycles = out.lag1_autocorrelation < kPeriodTwoAutocorrelation &&
                              out.alternation_over_d >= kPeriodTwoAlternationOverD
                          ? 2
                          : 1;
  return out;
}

}  // namespace shaker
