#pragma once
// Half Verlet neighbour list in CSR form, built from a cell grid, with the per-pair tangential
// history carried across rebuilds. Pairs (i, j) with i < j whose gap is below the skin are listed;
// the list is rebuilt when any particle has moved more than half the skin since the last build,
// so no contact can be missed in between (two particles close by at most skin in that time).

#include <cstdint>
#include <vector>

#include "util/state_archive.h"

namespace shaker::native {

class NeighbourList {
 public:
  /// skin: extra gap (m) kept in the list; keep_history: store one double per pair.
  NeighbourList(double skin, bool keep_history) : skin_(skin), keep_history_(keep_history) {}

  /// Rebuilds from positions and radii, carrying the history of pairs that stay listed. Returns
  /// false, leaving the list as it was, when a position is not finite (a blown-up state must end
  /// the run as a numerical failure, not size a grid from infinities). Call it from one thread,
  /// or from every thread of a parallel region, which then share the work (the same list).
  bool build(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r);
  /// Renames the particles after the arrays were re-sorted (where[old] = new), keeping every
  /// listed pair and its history; the next build() merges against the renamed rows. A pair's
  /// spring elongation is unchanged when its partners swap roles (the slip along t = z x n is the
  /// same seen from either side).
  void renumber(const std::vector<std::int32_t>& where);

  /// Positions at the last build, and the squared displacement (skin/2)^2 that forces a rebuild.
  const double* x_ref() const { return x_ref_.data(); }
  const double* y_ref() const { return y_ref_.data(); }
  double rebuild_threshold2() const { return 0.25 * skin_ * skin_; }

  std::size_t pair_count() const { return j_.size(); }
  const std::vector<std::int32_t>& row_start() const { return start_; }  ///< size N+1
  const std::vector<std::int32_t>& partner() const { return j_; }
  /// Row (first particle i) of each entry: lets the force pass run one flat loop over entries,
  /// with no inner loop whose varying trip count would mispredict at almost every row.
  const std::vector<std::int32_t>& owner() const { return i_; }
  /// (r_i + r_j)^2 of each entry: the touch test reads it in order instead of gathering two radii.
  const std::vector<double>& touch_distance2() const { return rs2_; }
  std::vector<double>& history() { return xi_; }  ///< empty when !keep_history
  const std::vector<double>& history() const { return xi_; }
  long rebuilds() const { return rebuilds_; }
  double skin() const { return skin_; }
  /// Bytes held (for the memory budget).
  std::size_t bytes() const;
  /// The list, its reference positions, spring history and rebuild count: what the next step needs
  /// (the cell grid is scratch, made again at each build).
  /// Sizes and partner indices fit n particles (a restored list).
  bool consistent(std::size_t n) const {
    if (start_.size() != n + 1 || start_[0] != 0 || x_ref_.size() != n || y_ref_.size() != n) return false;
    const std::size_t m = j_.size();
    if (i_.size() != m || rs2_.size() != m || (keep_history_ ? xi_.size() != m : !xi_.empty())) return false;
    for (std::size_t r = 0; r < n; ++r)
      if (start_[r + 1] < start_[r]) return false;
    if (static_cast<std::size_t>(start_[n]) != m) return false;
    for (std::size_t k = 0; k < m; ++k)
      if (j_[k] < 0 || static_cast<std::size_t>(j_[k]) >= n || i_[k] < 0 || static_cast<std::size_t>(i_[k]) >= n) return false;
    return true;
  }
  void persist(StateArchive& a) {
    a("start", start_), a("j", j_), a("i", i_), a("xi", xi_), a("rs2", rs2_);
    a("x_ref", x_ref_), a("y_ref", y_ref_), a("rebuilds", rebuilds_);
  }

 private:
  double skin_;
  bool keep_history_;
  std::vector<std::int32_t> start_, j_, i_;
  std::vector<double> xi_, rs2_;
  std::vector<double> x_ref_, y_ref_;
  // Scratch reused across builds (no allocation in steady state).
  std::vector<std::int32_t> cell_start_, cell_items_, cell_of_, new_start_, new_j_;
  std::vector<double> cell_x_, cell_y_, cell_r_;  ///< positions and radii in cell order
  std::vector<std::vector<std::int32_t>> parts_;  ///< each thread's rows of a build
  long nx_ = 0, ny_ = 0;                          ///< grid of the build in progress
  bool binned_ = false;

  bool bin(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r);
  void scan_rows(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r,
                 std::size_t i0, std::size_t i1, std::vector<std::int32_t>& rows);
  void place_rows(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r,
                  std::size_t i0, std::size_t i1, const std::vector<std::int32_t>& rows, std::size_t offset);
  std::vector<double> new_xi_;
  long rebuilds_ = 0;
};

}  // namespace shaker::native
