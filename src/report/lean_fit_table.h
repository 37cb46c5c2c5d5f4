#pragma once
// The stopping or reversal angle of the wall-band flow from a fit against the side walls' lean:
// per series, the outward leans (θ ≥ 0) fitted by y(θ) = c + (y0 - c) exp(-θ/τ) (results/decay_fit.h).

#include <vector>

#include "report/figure.h"
#include "results/sweep_series.h"

namespace shaker::report {

/// The fit table of the band series; adds inclined_fit.csv to `files`. Empty (no rows) when no
/// series has four outward leans with intervals.
Table lean_fit_table(const std::vector<Series>& band, std::vector<OutputFile>& files);

}  // namespace shaker::report
