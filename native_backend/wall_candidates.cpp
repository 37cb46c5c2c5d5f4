#include "native_backend/wall_candidates.h"

#include <algorithm>
#include <cmath>

namespace shaker::native {

bool WallCandidates::stale(const NeighbourList& nl, const WallGeometry& g) const {
  return nl.rebuilds() != list_build_ || std::abs(g.y_floor - y_floor_ref_) > 0.5 * nl.skin();
}

void WallCandidates::select(const ParticleArrays& p, const NeighbourList& nl, const WallGeometry& g,
                            WallContacts& wc) {
  const std::size_t n = p.size();
  const double* xr = nl.x_ref();
  const double* yr = nl.y_ref();
  const double skin = nl.skin();
  listed_.resize(n, 0);
  previous_.swap(index_);
  index_.clear();
  for (std::int32_t i : previous_) listed_[static_cast<std::size_t>(i)] = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p.r[i];
    const bool floor = g.floor && yr[i] - r - g.y_floor < skin;
    // The floor's motion since the selection (< skin/2) moves a leaning wall's face by at most as much.
    const bool left = g.left && g.left_distance(xr[i], yr[i]) - r < skin;
    const bool right = g.right && g.right_distance(xr[i], yr[i]) - r < skin;
    if (floor | left | right) {
      index_.push_back(static_cast<std::int32_t>(i));
      listed_[i] = 1;
    }
  }
  // Leaving the list means a positive gap to every wall; clear the state anyway, so a stale onset
  // flag or wall spring cannot survive to the next time the particle is listed.
  for (std::int32_t i : previous_) {
    const auto u = static_cast<std::size_t>(i);
    if (listed_[u]) continue;
    wc.touching[u] = 0;
    for (auto& xi : wc.xi)
      if (!xi.empty()) xi[u] = 0;
  }
  y_floor_ref_ = g.y_floor;
  list_build_ = nl.rebuilds();
}

void WallCandidates::renumber(const std::vector<std::int32_t>& where) {
  for (auto& i : index_) i = where[static_cast<std::size_t>(i)];
  std::sort(index_.begin(), index_.end());
  listed_.assign(where.size(), 0);
  for (std::int32_t i : index_) listed_[static_cast<std::size_t>(i)] = 1;
}

}  // namespace shaker::native
