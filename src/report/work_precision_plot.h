#pragma once
// The log-log plots of the bed-level work-precision section: per observable, the error against the
// wall time per simulated cycle, a curve per comparison (native ladder, Box2D self-convergence, Box2D
// model gap), the off-ladder knobs as labelled points and the noise floors as horizontal lines. An
// error at or below its noise floor is a hollow marker at the noise level, never a curve point.

#include <vector>

#include "report/figure.h"
#include "report/gnuplot_svg.h"
#include "study/work_precision/compare.h"

namespace shaker::report {

std::vector<Panel> work_precision_panels(const WpSet& set, const std::vector<WpComparison>& cs, const Gnuplot& gp);

}  // namespace shaker::report
