#include "results/flow_direction.h"

#include <cmath>

namespace shaker::report {

std::string resolved_direction(const Combined& band, const Combined& j) {
  if (!band.defined() || !band.has_interval()) return "n/a";
  if (band.lo >= -kStoppedBandOverDPerCycle && band.hi <= kStoppedBandOverDPerCycle) return "none";
  if (band.hi < 0 && j.defined() && j.value > 0) return "down";
  if (band.lo > 0 && j.defined() && j.value < 0) return "up";
  return "unresolved";
}

WallFlow wall_flow(const ResultSet& rs, int config, int point, Wall w) {
  WallFlow f;
  f.band = combined(rs, config, point, wall_quantity(w, "band_dy_rel_over_d_per_cycle"));
  f.j = combined(rs, config, point, wall_quantity(w, "J_per_cycle"));
  f.call = resolved_direction(f.band, f.j);
  return f;
}

std::string point_direction(const WallFlow& left, const WallFlow& right) {
  if (left.call == "n/a") return right.call;
  if (right.call == "n/a" || left.call == right.call) return left.call;
  return "mixed";
}

}  // namespace shaker::report
