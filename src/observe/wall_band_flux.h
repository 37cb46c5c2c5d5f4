#pragma once
// The convection direction at each side wall from a model-free test (docs/observables.md,
// "convection", wall band): the mean vertical one-cycle displacement of the particles that start
// in a band next to the wall, minus the mean displacement of all particles that start at the same
// height (the bed's compaction, which moves every particle down alike), per cycle, with the block
// interval of docs/observables.md section 1.
//
// Band: the kBandWidthOverD mean diameters next to the wall (measured normal to it, so the band
// of a leaning wall leans with it), start heights from kDepthLowOverH to
// kDepthHighOverH of the settled height H (away from the floor layer and the fluid surface).
// Heights are compared in rows of kRowOverD diameters. "down" when the 95 % interval of the
// relative displacement lies below zero, "up" when above, "none" otherwise: no extremum is
// located, so a cell whose centre cannot be found still has a direction.

#include <string>
#include <vector>

#include "observe/block_stats.h"
#include "backend/side_wall_frame.h"
#include "util/state_archive.h"

namespace shaker {

class WallBandFlux {
 public:
  static constexpr double kBandWidthOverD = 3.0;
  static constexpr double kDepthLowOverH = 0.1;
  static constexpr double kDepthHighOverH = 0.9;
  static constexpr double kRowOverD = 2.0;

  struct Reading {
    std::string direction = "none";
    Estimate dy_rel;     ///< m per cycle, relative to the bed at the same heights (< 0: down)
    Estimate flux_down;  ///< particles per cycle crossing downward through the band's width
    Estimate particles;  ///< particles in the band per cycle
  };

  /// W: container width, d: mean diameter, H: settled height (all m); cycles: measured cycles.
  void begin(double W, double d, double H, long cycles);
  /// The side walls' frames, for a container whose walls lean (after begin; default: vertical walls at 0 and W).
  void set_walls(const SideWallFrame& left, const SideWallFrame& right) { left_ = left, right_ = right; }
  /// One particle's one-cycle displacement in cycle `cycle`, start (x0, y0) in the container frame.
  void add(long cycle, double x0, double y0, double dy);
  /// Closes a cycle after all its displacements were added.
  void end_cycle(long cycle);
  /// The reading of wall `side` (0 left, 1 right) over the closed cycles.
  Reading reading(int side) const;

  double band_width() const { return band_; }
  double depth_low() const { return y_lo_; }
  double depth_high() const { return y_hi_; }

  void persist(StateArchive& a) {
    const auto frame = [&](const char* name, SideWallFrame& f) {
      a.nest(name, [&](StateArchive& s) { s("nx", f.nx), s("ny", f.ny), s("tx", f.tx), s("ty", f.ty), s("x0", f.x0); });
    };
    frame("left_wall", left_), frame("right_wall", right_);
    a("W", W_), a("band", band_), a("y_lo", y_lo_), a("y_hi", y_hi_), a("row", row_), a("rows", rows_);
    a("row_n", row_n_), a("row_dy", row_dy_);
    a("band_n_left", band_n_[0]), a("band_n_right", band_n_[1]), a("band_dy_left", band_dy_[0]), a("band_dy_right", band_dy_[1]);
    a("num_left", num_[0]), a("num_right", num_[1]), a("den_left", den_[0]), a("den_right", den_[1]);
  }
 private:
  SideWallFrame left_, right_;
  double W_ = 0, band_ = 0, y_lo_ = 0, y_hi_ = 0, row_ = 0;
  int rows_ = 0;
  std::vector<double> row_n_, row_dy_;          ///< the open cycle, per row: all particles
  std::vector<double> band_n_[2], band_dy_[2];  ///< the open cycle, per row: band particles
  std::vector<double> num_[2], den_[2];         ///< per closed cycle: sum of relative dy, band count
};

}  // namespace shaker
