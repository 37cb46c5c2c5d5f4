#pragma once
// The resolved direction of a wall's flow over the seeds of one point (docs/direction_map.md, "A
// point's direction"): the pooled wall-band displacement decides, and the stream function's J must
// agree in sign; a band known to lie within ±0.01 d per cycle is a stopped flow.

#include <string>

#include "results/combined.h"
#include "results/point_values.h"
#include "results/result_set.h"

namespace shaker::report {

/// A band displacement whose 95 % interval lies within ± this (d per cycle) is a stopped flow: about
/// a ninth of the Table 1 wall flow (-0.08 to -0.10 d per cycle). Fixed before the map was run.
inline constexpr double kStoppedBandOverDPerCycle = 0.01;

struct WallFlow {
  Combined band;     ///< band_dy_rel_over_d_per_cycle (< 0: down)
  Combined j;        ///< J_per_cycle (> 0: down)
  std::string call;  ///< "down", "up", "none", "unresolved"; "n/a" without a band
};

/// The call from a pooled band displacement and a pooled J.
std::string resolved_direction(const Combined& band, const Combined& j);

/// One wall's flow at (config, point).
WallFlow wall_flow(const ResultSet& rs, int config, int point, Wall w);

/// Both walls': their common call, or "mixed" where they differ ("n/a" where neither has one).
std::string point_direction(const WallFlow& left, const WallFlow& right);

}  // namespace shaker::report
