#pragma once
// The stopping or reversal angle of the wall-band flow from a fit against the side walls' lean:
// per series, the outward leans (θ ≥ 0) fitted by y(θ) = c + (y0 - c) exp(-θ/τ) (results/decay_fit.h).

#include <vector>

#include "report/figure.h"
#include "results/decay_fit.h"
#include "results/sweep_series.h"

namespace shaker::report {

struct LeanFit {
  int config = -1;
  std::string label;         ///< the series (configuration and sweep family)
  std::string config_label;  ///< the configuration alone
  DecayFit fit;
  bool flows = false;  ///< the fitted vertical-wall flow's interval excludes 0
  bool all_runs = false;  ///< the fit of every run of the configuration, over its series
};

/// The fit of every band series with four outward leans with intervals.
std::vector<LeanFit> lean_fits(const std::vector<Series>& band, const ResultSet& rs);

/// The fit table; adds inclined_fit.csv to `files`. Empty (no rows) without fits.
Table lean_fit_table(const std::vector<LeanFit>& fits, std::vector<OutputFile>& files);

/// One sentence on where the rolls stop or reverse per configuration (the fit of all its runs where
/// it has several series), or "" without a fit.
std::string lean_fit_finding(const std::vector<LeanFit>& fits, double largest_lean);

}  // namespace shaker::report
