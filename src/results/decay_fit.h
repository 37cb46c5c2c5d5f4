#pragma once
// A fit of a measured quantity that decays with a control parameter toward a level it keeps:
//   y(x) = c + (y0 - c) exp(-x / tau)
// (the wall-band flow against the side walls' lean: y0 the flow at vertical walls, tau the decay
// length in degrees, c the flow that remains at large leans). Weighted least squares with each
// point's 95 % interval as its error; the intervals of the fitted numbers come from a parametric
// bootstrap with a fixed seed, so the same points give the same intervals.

#include <cstdint>
#include <vector>

#include "results/combined.h"

namespace shaker::report {

struct DecayFitPoint {
  double x = kNaN;
  double y = kNaN;
  double sigma = kNaN;  ///< one standard error (a 95 % half-width / 1.96)
};

/// A fitted number with its 95 % percentile interval over the bootstrap; `hi` is +inf where more
/// than 2.5 % of the resamples never reach the level (the crossing lies beyond what the data bound).
struct FittedNumber {
  double value = kNaN, lo = kNaN, hi = kNaN;
};

struct DecayFit {
  bool ok = false;          ///< at least four points with an error, and a decay found
  int points = 0;
  double x_min = kNaN, x_max = kNaN;
  FittedNumber y0;          ///< the fitted value at x = 0
  FittedNumber tau;         ///< decay length, in units of x
  FittedNumber asymptote;   ///< c, the level at large x
  FittedNumber level_crossing;  ///< where |y| falls to `level_fraction` of |y0| (NaN: it levels off above, or beyond x_max)
  FittedNumber zero_crossing;   ///< where y changes sign (NaN: c has y0's sign, or beyond x_max)
  double chi2_per_dof = kNaN;
  double error_scale = 1;   ///< the errors were scaled by this (sqrt(chi2/dof) when it exceeds 1)
  int resamples = 0;
};

struct DecayFitOptions {
  double level_fraction = 0.1;
  int resamples = 2000;
  std::uint64_t seed = 20261221;
};

/// Points with a non-finite value or error, or an error <= 0, are left out.
DecayFit fit_decay(const std::vector<DecayFitPoint>& points, const DecayFitOptions& options = {});

/// The point of a combined reading: its value with its 95 % half-width / 1.96 as the error.
DecayFitPoint decay_fit_point(double x, const Combined& y);

}  // namespace shaker::report
