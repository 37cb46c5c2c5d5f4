#pragma once
// The container's walls as the native force pass sees them: their geometry at the force
// evaluation, the per-particle wall contacts (springs and touch flags), and the wall loads, summed
// contact by contact (one thread) or logged and summed after the pass (several threads).

#include <cstdint>
#include <vector>

#include "backend/wall_loads.h"

namespace shaker::native {

/// Geometry of the container at the force evaluation (lab frame).
struct WallGeometry {
  bool floor = false, left = false, right = false;
  double y_floor = 0;       ///< m
  double v_wall = 0;        ///< vertical velocity of the container (m/s)
  double width = 0;         ///< m; left wall's foot at x = 0, right's at x = width
  double top = 0;           ///< lab y of the side walls' top (m)
  /// cos and sin of each side wall's lean from the vertical (positive outward): inward normals
  /// (cos_l, sin_l) and (-cos_r, sin_r), as scene/side_wall_frame.h. A vertical wall has 1 and 0,
  /// and then every distance below is bit for bit the vertical wall's (x * 1 + y * 0 = x).
  double cos_l = 1, sin_l = 0, cos_r = 1, sin_r = 0;

  /// Signed distance of a centre (x, y) from the left and right faces (positive inside).
  double left_distance(double x, double y) const { return x * cos_l + (y - y_floor) * sin_l; }
  double right_distance(double x, double y) const { return (width - x) * cos_r + (y - y_floor) * sin_r; }
};

/// Per-particle tangential spring elongation for each wall (empty when no history is kept) and the
/// contact flags used to count onsets (bit w set = touching wall w).
struct WallContacts {
  std::vector<double> xi[3];
  std::vector<std::uint8_t> touching;
  /// The tangential force of each wall's contact in the last force pass (N, along t = (-n_y, n_x)),
  /// kept only while frames ask for it (empty otherwise); valid where `touching` has the wall's bit.
  std::vector<double> ft[3];
};

/// Wall loads summed as the contacts come (one thread: in candidate order), in a copy of its own
/// that goes to `out` when the pass ends: the sums are the same, and a local copy is one the
/// compiler may keep in registers (stores to the wall springs cannot alias it), where a sum in the
/// backend's record is a chain of loads and stores through memory, a few cycles a contact.
class WallLoadSum {
 public:
  explicit WallLoadSum(WallLoads& out) : out_(out), sum_(out) {}
  WallLoadSum(const WallLoadSum&) = delete;
  WallLoadSum& operator=(const WallLoadSum&) = delete;
  ~WallLoadSum() { out_ = sum_; }
  void add(int wall, double fx, double fy, bool onset) {
    WallLoad& l = sum_.wall[wall];
    l.fx += fx, l.fy += fy;
    ++l.contacts;
    l.onsets += onset;
  }
  template <int W>
  void add(double fx, double fy, bool onset) {
    add(W, fx, fy, onset);
  }

 private:
  WallLoads& out_;
  WallLoads sum_;
};

/// One thread's wall contacts in candidate order, summed after the force pass in thread order:
/// the same additions in the same order as one thread's WallLoadSum, whatever the split.
struct WallLoadLog {
  std::vector<std::uint8_t> wall, onset;
  std::vector<double> fx, fy;
  void clear() { wall.clear(), onset.clear(), fx.clear(), fy.clear(); }
  template <int W>
  void add(double cfx, double cfy, bool on) {
    wall.push_back(static_cast<std::uint8_t>(W)), onset.push_back(on), fx.push_back(cfx), fy.push_back(cfy);
  }
  void add_to(WallLoads& loads) const {
    WallLoadSum sum{loads};
    for (std::size_t e = 0; e < wall.size(); ++e) sum.add(wall[e], fx[e], fy[e], onset[e] != 0);
  }
};

}  // namespace shaker::native
