#pragma once
// Figs. 2 and 3: the boundary-layer width w/d against W/d, the cell-centre height h/d against H/d,
// and J/(w/d) against a/d and against a ω, one series per configuration (and sweep family), with
// the combined 95 % intervals as error bars. A figure is drawn only when some configuration has a
// sweep along its axis; otherwise it says "no runs for this figure".

#include <vector>

#include "report/figure.h"
#include "report/gnuplot_svg.h"
#include "results/result_set.h"

namespace shaker::report {

/// Fig. 2 (width and depth panels); writes fig2_width.csv and fig2_depth.csv into `files`.
Figure width_depth_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files);
/// Fig. 3 (amplitude and velocity panels); writes fig3_amplitude.csv into `files`.
Figure amplitude_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files);
/// Inclined side walls: the signed wall-band displacement and the net side-wall drag against the
/// walls' lean, per configuration; writes inclined_walls.csv (with what the bed does at each angle).
Figure inclined_walls_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files);

}  // namespace shaker::report
