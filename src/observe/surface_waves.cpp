#include "observe/surface_waves.h"

#include <cmath>
#include <vector>

namespace shaker {

SurfaceWaves surface_waves(std::span<const double> top, long cycles, int columns, double d, int lag) {
  SurfaceWaves out;
  out.lag = lag;
  if (lag < 1 || cycles < lag + 1 || columns < 2 || !(d > 0) || top.size() < static_cast<std::size_t>(cycles) * columns) return out;
  auto at = [&](long c, int k) { return top[static_cast<std::size_t>(c) * columns + k]; };
  std::vector<double> col_mean(columns, kNaN);
  for (int k = 0; k < columns; ++k) {
    double s = 0;
    long n = 0;
    for (long c = 0; c < cycles; ++c)
      if (std::isfinite(at(c, k))) s += at(c, k), ++n;
    if (n > 0) col_mean[k] = s / n;
  }
  // The pattern of each cycle: the deviation from the column means, less its own mean over columns.
  std::vector<double> pat(static_cast<std::size_t>(cycles) * columns, kNaN);
  double sq = 0;
  long sq_n = 0;
  for (long c = 0; c < cycles; ++c) {
    double s = 0;
    int n = 0;
    for (int k = 0; k < columns; ++k)
      if (std::isfinite(at(c, k)) && std::isfinite(col_mean[k])) s += at(c, k) - col_mean[k], ++n;
    if (n < 2) continue;
    for (int k = 0; k < columns; ++k)
      if (std::isfinite(at(c, k)) && std::isfinite(col_mean[k])) {
        const double v = at(c, k) - col_mean[k] - s / n;
        pat[static_cast<std::size_t>(c) * columns + k] = v;
        sq += v * v, ++sq_n;
      }
  }
  std::vector<double> num(cycles - lag, kNaN), den(cycles - lag, kNaN);
  for (long c = 0; c + lag < cycles; ++c) {
    double p = 0, q = 0;
    int n = 0;
    for (int k = 0; k < columns; ++k) {
      const double a = pat[static_cast<std::size_t>(c) * columns + k], b = pat[static_cast<std::size_t>(c + lag) * columns + k];
      if (std::isfinite(a) && std::isfinite(b)) p += a * b, q += a * a, ++n;
    }
    if (n >= 2) num[c] = p, den[c] = q;
  }
  out.pattern_correlation = block_ratio(num, den);
  out.pattern_rms_over_d = sq_n > 0 ? std::sqrt(sq / sq_n) / d : kNaN;
  out.standing_waves = out.pattern_correlation.has_interval() &&
                       out.pattern_correlation.hi < kStandingWaveCorrelation &&
                       out.pattern_rms_over_d >= kStandingWaveRmsOverD;
  return out;
}

}  // namespace shaker
