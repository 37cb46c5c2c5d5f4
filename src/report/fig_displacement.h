#pragma once
// Fig. 1: the displacement-per-cycle field of each configuration, side by side per scene point,
// from the runs' displacement_field.csv (combined over seeds: per bin, the sample-weighted mean).

#include <vector>

#include "report/figure.h"
#include "report/gnuplot_svg.h"
#include "results/result_set.h"

namespace shaker::report {

/// The figure, and fig1_displacement_<config>.csv per configuration into `files`.
Figure displacement_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files);

}  // namespace shaker::report
