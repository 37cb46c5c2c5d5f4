#pragma once
// Standing waves of the free surface (docs/observables.md, "surface_profile"): above Γ ≈ 2 a
// vibrated bed forms a pattern across its width that alternates from one cycle to the next (f/2
// waves), or every other cycle where the bed itself has doubled its period (f/4 waves). Per column
// and phase-0 frame the surface height less the column's mean over the run and less the cycle's
// mean over the columns is the pattern δ_c(k); its correlation with the pattern `lag` cycles later,
// Σ δ_c δ_{c+lag} / Σ δ_c², is near -1 for such waves and positive for a rough surface that only
// drifts.

#include <span>

#include "observe/block_stats.h"

namespace shaker {

struct SurfaceWaves {
  int lag = 1;                        ///< cycles between the patterns compared
  Estimate pattern_correlation;       ///< ratio of block sums over the cycle pairs
  double pattern_rms_over_d = kNaN;   ///< rms of δ over columns and cycles (d)
  bool standing_waves = false;
};

/// Thresholds of the call (fixed before any map point was run): the correlation's 95 % interval
/// lies below -0.25 and the pattern's rms is at least half a diameter.
inline constexpr double kStandingWaveCorrelation = -0.25;
inline constexpr double kStandingWaveRmsOverD = 0.5;

/// From the surface heights top[c * columns + k] (m; NaN: empty column that cycle) of `cycles`
/// consecutive measured cycles, the mean diameter d (m) and the lag (1 or 2 cycles).
SurfaceWaves surface_waves(std::span<const double> top, long cycles, int columns, double d, int lag = 1);

}  // namespace shaker
