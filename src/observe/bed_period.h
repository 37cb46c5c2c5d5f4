#pragma once
// The bed's period in vibration cycles (docs/observables.md, "bed_state"): a bed that lands once
// every two cycles (period doubling, expected for an inelastic bed near Γ ≈ 3.5–4) sits at another
// height in alternate stroboscopic (phase-0) frames, so the phase-0 centre-of-mass height
// alternates; a period-1 bed repeats it up to noise.

#include <span>

namespace shaker {

struct BedPeriod {
  int period_cycles = 1;            ///< 1, or 2 where the phase-0 height alternates
  double lag1_autocorrelation = 0;  ///< of the phase-0 centre-of-mass height (NaN: too few cycles)
  double alternation_over_d = 0;    ///< half the rms change of that height from one cycle to the next (d)
  long cycles = 0;                  ///< consecutive cycle pairs behind the numbers
};

/// Thresholds of the period-2 call (fixed before any map point was run): the lag-1 autocorrelation
/// below -0.5 and an alternation of at least 0.05 d (the phase-0 height of a settled period-1 bed
/// moves by a hundredth of that from one cycle to the next).
inline constexpr double kPeriodTwoAutocorrelation = -0.5;
inline constexpr double kPeriodTwoAlternationOverD = 0.05;

/// From the phase-0 centre-of-mass heights of consecutive measured cycles (m; NaN where a cycle has
/// none: pairs across it are left out) and the mean diameter d (m).
BedPeriod bed_period(std::span<const double> phase0_com_m, double d);

}  // namespace shaker
