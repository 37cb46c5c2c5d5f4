#pragma once
// The direction map (docs/direction_map.md): per configuration, the scene points that differ only
// in the walls' lean and the shaking strength Γ, each called down / up / none / unresolved from its
// pooled wall flow, drawn over (θ, Γ), tabulated beside the drag, the walls' vertical force, the
// heap, the flight, the bed's period and standing waves, with the boundaries where the call changes.

#include <string>
#include <vector>

#include "report/figure.h"
#include "report/gnuplot_svg.h"
#include "results/result_set.h"

namespace shaker::report {

struct MapPoint {
  int point = -1;
  double tilt_deg = 0, gamma = 0;
};

/// One configuration's points of one family (the same scene but for lean and Γ), by lean then Γ.
struct DirectionMap {
  int config = -1;
  std::vector<MapPoint> points;
};

/// The maps among the runs: families with at least two values of Γ that have two leans each.
std::vector<DirectionMap> direction_maps(const ResultSet& rs);

/// The report's section: a panel and a boundary table per map, the point table, direction_map.csv.
Figure direction_map_figure(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files);

}  // namespace shaker::report
