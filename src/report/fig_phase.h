#pragma once
// Fig. 4: the side walls' total tangential force on the bed against the phase, overlaid per
// configuration (in bed weights M g, with the per-bin 95 % band), and the side-wall contacts and
// collision onsets against the phase. Phase profiles are combined over seeds bin by bin.

#include <vector>

#include "report/figure.h"
#include "report/gnuplot_svg.h"
#include "results/result_set.h"

namespace shaker::report {

/// The figure; writes fig4_wall_shear.csv and fig4_contacts.csv into `files`.
Figure phase_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files);

}  // namespace shaker::report
