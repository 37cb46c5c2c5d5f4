#pragma once
// Figs. 2 and 3: the side-wall convection cells (docs/observables.md, "convection").
//
// Each particle's one-cycle displacement (phase-0 frame to the next, container frame) is a straight
// segment. Its exact crossings of the horizontal lines y_j = j d/2 are counted, per line and per
// x-bin of width ~d/2, upward and downward, separately for each of the 10 blocks of cycles. From
// these counts:
//   psi(X, y_j) = [net upward crossings of the segment 0 <= x < X at y_j] per cycle
//                 - (X / W) [net upward crossings of the whole line] per cycle,
// the stream function of the per-cycle particle flux measured relative to the width-mean vertical
// flux (the second term removes uniform compaction drift; psi = 0 on both walls). The left cell's
// centre is the extremum of |psi_s| over x <= W/2 (psi_s: psi averaged over a 2d x 2d box), the
// right cell's over x >= W/2, refined by a parabola through the neighbouring nodes; w is the wall
// to centre distance, h the floor to centre height. J (per wall) is the net DOWNWARD particle count
// per cycle through the horizontal segment from the wall to the centre at height h, relative to the
// width-mean flux (J = -psi for the left wall, +psi for the right), averaged over the 5 lines
// within +-1 d of h. J's 95 % interval is cross-fitted (each block's J is evaluated at the centre
// found from the other half of the blocks), so that locating the extremum in noise cannot by
// itself make J look significant. J, w and h are the strength and geometry of the cell; the
// direction comes from the model-free wall band (WallBandFlux), which needs no located centre.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "observe/block_stats.h"
#include "observe/observer.h"
#include "observe/stroboscope.h"
#include "observe/wall_band_flux.h"
#include "util/state_archive.h"

namespace shaker {

class ConvectionCells : public Observer {
 public:
  static constexpr double kLineSpacingOverD = 0.5;
  static constexpr double kSmoothHalfWidthOverD = 1.0;
  static constexpr int kJLinesHalf = 2;  ///< J averaged over lines j0-2..j0+2 (+-1 d)

  struct Centre {
    double x = kNaN, y = kNaN;  ///< m, container frame
    double psi = kNaN;          ///< smoothed psi there (particles per cycle)
    bool at_search_edge = false;
  };
  /// Counts through one wall's segment at one height, per cycle.
  struct SegmentFlux {
    double down = kNaN, up = kNaN;  ///< gross crossings
    double share = kNaN;            ///< (w/W) x net downward crossings of the whole line
    double net() const { return down - up - share; }
  };
  struct Cell {
    std::string direction = "none";    ///< from the wall band
    std::string J_direction = "none";  ///< from the cross-fitted J interval (down / up / none)
    WallBandFlux::Reading band;
    Centre centre;
    double w = kNaN, h = kNaN;  ///< m
    Estimate w_est, h_est;      ///< jackknife over blocks (m)
    Estimate J, J_down, J_up;   ///< cross-fitted, particles per cycle
    double J_at_centre = kNaN;  ///< J evaluated at the centre found from all data
    double share = kNaN;        ///< the compaction share removed from J (per cycle)
  };

  std::string name() const override { return "convection"; }
  int frames_per_cycle() const override { return 1; }
  void begin(const RunContext& ctx) override;
  void on_frame(const Frame& f) override;
  nlohmann::json finish() override;
  std::vector<std::pair<std::string, std::string>> files() const override;

  /// After finish().
  const Cell& left() const { return cell_[0]; }
  const Cell& right() const { return cell_[1]; }
  double bed_height() const { return H_; }

  void persist(StateArchive& a) override {
    a.nest("plan", [&](StateArchive& s) { plan_.persist(s); });
    a.nest("stroboscope", [&](StateArchive& s) { strobe_.persist(s); });
    a.nest("wall_band", [&](StateArchive& s) { band_.persist(s); });
    a("lines", nl_), a("x_bins", nxb_), a("dl", dl_), a("dx", dx_);
    a("up", up_), a("down", down_), a("block_cycles", block_cycles_), a("H", H_), a("H_source", H_source_);
  }
 private:
  struct Counts {  ///< summed over a set of blocks
    std::vector<double> up, down;  ///< [line][xbin]
    double cycles = 0;
  };
  void make_grid(const Frame& f);
  void add_segment(int block, double x0, double y0, double x1, double y1);
  Counts sum_blocks(const std::vector<int>& blocks) const;
  std::vector<double> stream_function(const Counts& c) const;  ///< [line][node], per cycle
  std::vector<double> smooth(const std::vector<double>& psi) const;
  Centre find_centre(const std::vector<double>& psi_s, int side) const;
  SegmentFlux flux(const Counts& c, double w, double h, int side) const;
  double cum(const std::vector<double>& v, int line, double X) const;

  RunContext ctx_;
  bool applicable_ = false;
  BlockPlan plan_;
  Stroboscope strobe_;
  int nl_ = 0, nxb_ = 0;
  double dl_ = 0, dx_ = 0;
  std::vector<std::uint32_t> up_, down_;  ///< [block][line][xbin] crossing counts
  std::vector<double> block_cycles_;
  double H_ = 0;
  std::string H_source_;
  Cell cell_[2];
  WallBandFlux band_;
  std::vector<double> psi_, psi_s_;
  std::string csv_;
};

}  // namespace shaker
