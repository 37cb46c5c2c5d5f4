#pragma once
// The entries of the neighbour list that can touch soon: a Verlet list nested in the neighbour
// list, with a smaller skin. The one-thread force pass screens every listed pair at every step,
// and most listed pairs are far from touching; this list keeps those whose gap was below
// inner_skin when it was made, and is made again (from the neighbour list, not from a cell grid)
// when a particle has moved inner_skin/2 since, or the neighbour list was rebuilt.
//
// It changes no bit: its entries are a subset of the neighbour list's, in the same order, holding
// every pair that touches until it is made again, so the touching pairs, the order their forces
// are added in and every spring are those of the whole list. The springs live here while the list
// is in use (the force pass reads and writes them in this list's order) and are written back to
// the neighbour list (sync_to) before that list is rebuilt, renumbered or saved. An entry left
// out is not touching when the list is made, so its spring is dropped then (* 0, exactly as the
// touch test drops it; idempotent on a spring already dropped).

#include <cmath>
#include <cstdint>
#include <vector>

#include "native_backend/neighbour_list.h"
#include "native_backend/particle_arrays.h"

namespace shaker::native {

/// The inner skin as a fraction of the neighbour list's (see docs/performance.md for the choice).
inline constexpr double kInnerSkinFraction = 0.1;

class InnerPairList {
 public:
  /// skin: the inner skin (m), at most the neighbour list's.
  explicit InnerPairList(double skin = 0) : skin_(skin) {}

  /// Whether it must be made again before the next force pass.
  bool stale(const NeighbourList& nl) const { return !built_ || built_for_ != nl.rebuilds(); }
  /// A particle moved past inner_skin/2 (the kick-drift sweep tests it against x_ref, y_ref).
  void moved() { moved_ = true; }
  bool must_remake(const NeighbourList& nl) const { return moved_ || stale(nl); }

  /// Writes the springs back, drops the list's entries and makes it again from nl at the current
  /// positions.
  void make(NeighbourList& nl, const ParticleArrays& p);
  /// Writes the springs back into nl (the entries it was made from) and forgets its entries: call
  /// before nl is rebuilt, renumbered or saved.
  void release(NeighbourList& nl);
  /// Writes the springs back into nl, keeping the list in use.
  void sync_to(NeighbourList& nl) const;
  /// Forgets its entries without writing them back (the neighbour list was replaced: a restore).
  void forget() { built_ = false, moved_ = false, cut_for_ = -1; }

  /// The reference positions for the move test, and the squared move (inner_skin/2)^2 that
  /// forces a new list. Sized to the particles once made.
  const double* x_ref() const { return x_ref_.data(); }
  const double* y_ref() const { return y_ref_.data(); }
  /// A hair below (skin/2)^2: a pair left out by a rounding at exactly the cut is still caught.
  double remake_threshold2() const { return 0.25 * 0.999 * skin_ * skin_; }
  /// Whether, while no particle has moved past the remake threshold since the list was made, none
  /// can have moved past sqrt(limit2) since the neighbour list was built: the triangle inequality,
  /// |x - x_nl| <= |x - x_ref| + |x_ref - x_nl|, with the largest second term, taken when made,
  /// and a margin far above the rounding of the squared distances. Then the kick-drift sweep
  /// need not test the neighbour list's move.
  bool bounds_outer_move(double limit2) const {
    return built_ && std::sqrt(remake_threshold2()) + std::sqrt(max_offset2_) < (1 - 1e-6) * std::sqrt(limit2);
  }
  long remakes() const { return remakes_; }

  // The neighbour list's interface, for the force pass.
  const std::vector<std::int32_t>& row_start() const { return start_; }
  const std::vector<std::int32_t>& partner() const { return j_; }
  const std::vector<std::int32_t>& owner() const { return i_; }
  const std::vector<double>& touch_distance2() const { return rs2_; }
  std::vector<double>& history() { return xi_; }
  const std::vector<double>& history() const { return xi_; }
  std::size_t pair_count() const { return j_.size(); }
  std::size_t bytes() const;

 private:
  double skin_;
  bool built_ = false, moved_ = false;
  long built_for_ = -1;  ///< the neighbour list's rebuild count when made
  long remakes_ = 0;
  std::vector<std::int32_t> start_, j_, i_, k_;  ///< k_: the entry of the neighbour list
  std::vector<double> rs2_, xi_, x_ref_, y_ref_;
  std::vector<double> cut2_;  ///< (r_i + r_j + skin)^2 of the neighbour list's entries
  long cut_for_ = -1;         ///< the list's rebuild count cut2_ was made for
  std::vector<double> dx_, dy_;  ///< scratch of make
  double max_offset2_ = INFINITY;  ///< the largest squared distance of x_ref from the neighbour list's reference
};

}  // namespace shaker::native
