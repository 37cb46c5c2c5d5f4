#pragma once
// The particles that can touch a wall before the next neighbour-list rebuild, so the wall pass
// visits a few per cent of the bed instead of all of it.
//
// A particle is a candidate when, at the list's reference positions, it is within the skin of a
// side wall or of the floor at the floor's position then. Off the list, a particle has moved less
// than skin/2 since the reference (else the list is rebuilt) and the floor has moved less than
// skin/2 (else the candidates are re-selected), so its gap to every wall is still positive.

#include <cstdint>
#include <vector>

#include "native_backend/neighbour_list.h"
#include "native_backend/particle_arrays.h"
#include "native_backend/walls.h"
#include "util/state_archive.h"

namespace shaker::native {

class WallCandidates {
 public:
  /// True when the list must be re-selected: the neighbour list was rebuilt or the floor moved
  /// more than skin/2 since the last selection.
  bool stale(const NeighbourList& nl, const WallGeometry& g) const;
  /// Re-selects; particles that leave the list get their wall springs and contact flags cleared.
  void select(const ParticleArrays& p, const NeighbourList& nl, const WallGeometry& g, WallContacts& wc);

  /// Renames the particles after the arrays were re-sorted (where[old] = new); the index stays
  /// ascending.
  void renumber(const std::vector<std::int32_t>& where);
  bool consistent(std::size_t n) const {
    if (listed_.size() != n && !listed_.empty()) return false;
    for (const auto* v : {&index_, &previous_})
      for (std::int32_t i : *v)
        if (i < 0 || static_cast<std::size_t>(i) >= n) return false;
    return true;
  }
  void persist(StateArchive& a) {
    a("index", index_), a("previous", previous_), a("listed", listed_);
    a("y_floor_ref", y_floor_ref_), a("list_build", list_build_);
  }

  const std::vector<std::int32_t>& index() const { return index_; }
  std::size_t bytes() const {
    return (index_.capacity() + previous_.capacity()) * sizeof(std::int32_t) + listed_.capacity();
  }

 private:
  std::vector<std::int32_t> index_, previous_;
  std::vector<std::uint8_t> listed_;
  double y_floor_ref_ = 0;
  long list_build_ = -1;  ///< NeighbourList::rebuilds() at the last selection
};

}  // namespace shaker::native
