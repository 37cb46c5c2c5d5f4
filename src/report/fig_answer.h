#pragma once
// The report's headline figure: per configuration and scene point, the wall-band flux (the flow's
// strength, mean of the two walls) against the net side-wall drag in bed weights, with both
// intervals. If the Fig. 4 drag drove the wall flow, the points would fall on one curve through 0.

#include <vector>

#include "report/figure.h"
#include "report/gnuplot_svg.h"
#include "results/result_set.h"

namespace shaker::report {

Figure answer_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files);

}  // namespace shaker::report
