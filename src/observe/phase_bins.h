#pragma once
// Phase bins of the vibration cycle. Step k (1..spc) of a cycle covers the phase interval
// [(k-1), k] * 360/spc degrees; it belongs to the bin that contains its midpoint, so that each bin
// of width 360/bins gets the steps whose time lies inside it (no half-step shift).

#include <vector>

namespace shaker {

inline constexpr int kPhaseBins = 72;  ///< 5 degree bins (Fig. 4 needs >= 36)

/// Bin (0..bins-1) of step k = 1..spc.
inline int phase_bin_of_step(long k, long spc, int bins) {
  long b = ((2 * k - 1) * bins) / (2 * spc);
  if (b < 0) b = 0;
  if (b >= bins) b = bins - 1;
  return static_cast<int>(b);
}

/// Centres of the bins in degrees.
inline std::vector<double> phase_bin_centres_deg(int bins) {
  std::vector<double> c(bins);
  for (int b = 0; b < bins; ++b) c[b] = (b + 0.5) * 360.0 / bins;
  return c;
}

/// Number of steps of a cycle that fall in each bin.
inline std::vector<long> steps_per_phase_bin(long spc, int bins) {
  std::vector<long> n(bins, 0);
  for (long k = 1; k <= spc; ++k) ++n[phase_bin_of_step(k, spc, bins)];
  return n;
}

}  // namespace shaker
