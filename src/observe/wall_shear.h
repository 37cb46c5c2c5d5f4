#pragma once
// Fig. 4: the total tangential force of both side walls on the bed against phase, and what it adds
// up to per cycle (docs/observables.md, "wall_shear").
//
// Per step, F_t = the sum over both side walls of the load along the wall, positive up it (for a
// vertical wall loads[w].fy, positive = upward on the bed), and F_n = the sum of the loads' normal
// magnitudes (|loads[w].fx| for a vertical wall); backend/side_wall_frame.h has the frames.
// Phase profiles are bin means over steps and cycles (72 bins of 5 degrees). Per cycle: impulse_down = -sum(min(F_t, 0)) dt, impulse_up =
// sum(max(F_t, 0)) dt, net = sum(F_t) dt / T (the cycle-mean force), and the net split by the bed
// windows of BedMotion (flight / impact / rest), each a contribution to the cycle-mean force.
// The same split is also given by fixed phase windows (each phase bin assigned to the event window
// that holds most of its steps) and with each window edge moved by +-5 degrees, so a reader can see
// whether a conclusion about the split depends on where an edge lies.

#include <string>
#include <utility>
#include <vector>

#include "observe/bed_motion.h"
#include "observe/block_stats.h"
#include "observe/observer.h"
#include "backend/side_wall_frame.h"
#include "observe/phase_bins.h"
#include "util/state_archive.h"

namespace shaker {

class WallShear : public Observer {
 public:
  explicit WallShear(int bins = kPhaseBins) : bins_(bins) {}

  std::string name() const override { return "wall_shear"; }
  bool needs_wall_loads() const override { return true; }
  int frames_per_cycle() const override { return 1; }  ///< momentum anchor for the impact window
  void begin(const RunContext& ctx) override;
  void on_step(const StepSample& s) override;
  void on_frame(const Frame& f) override { motion_.on_frame(f); }
  nlohmann::json finish() override;
  std::vector<std::pair<std::string, std::string>> files() const override;

  void persist(StateArchive& a) override {
    a.nest("bed_motion", [&](StateArchive& s) { motion_.persist(s); });
    a("bin_steps", bin_steps_), a("tang", tang_), a("norm", norm_), a("floor", floor_);
    a("win_steps", win_steps_), a("bin_win", bin_win_), a("down", down_), a("up", up_), a("net", net_);
    a("left", left_), a("right", right_), a("vertical", vertical_), a("win_imp", win_imp_), a("steps_seen", steps_seen_);
    a("cycle_ft", cyc_ft_), a("cycle_window", cyc_win_), a("shift_imp", shift_imp_);
  }
 private:
  int bins_;
  RunContext ctx_;
  SideWallFrame left_frame_ = side_wall_frame(ContainerSpec{}, Wall::Left);
  SideWallFrame right_frame_ = side_wall_frame(ContainerSpec{}, Wall::Right);
  bool applicable_ = false;
  long spc_ = 0, cycles_ = 0;
  BedMotion motion_;
  std::vector<long> bin_steps_;          ///< steps per bin in one cycle
  std::vector<double> tang_, norm_, floor_;  ///< [cycle][bin] sums of force over steps
  std::vector<double> win_steps_;        ///< [cycle][window] steps in the window
  std::vector<double> bin_win_;          ///< [bin][window] steps (all cycles)
  std::vector<double> down_, up_, net_;  ///< [cycle] impulses (N s)
  std::vector<double> left_, right_;     ///< [cycle] net impulse of each side wall (N s)
  std::vector<double> vertical_;         ///< [cycle] lab-vertical impulse of both side walls (N s)
  std::vector<double> win_imp_;          ///< [cycle][window] net impulse (N s)
  std::vector<long> steps_seen_;         ///< [cycle]
  // Edge shifts of the event windows, evaluated at the end of each cycle from its steps.
  static constexpr int kEdgeShifts = 4;  ///< landing -5, landing +5, impact end -5, impact end +5 deg
  void close_cycle(long c);
  std::vector<double> cyc_ft_;           ///< the open cycle's F_t dt per step
  std::vector<unsigned char> cyc_win_;   ///< the open cycle's window per step
  std::vector<double> shift_imp_;        ///< [cycle][shift][window] net impulse (N s)
  std::string csv_;
};

}  // namespace shaker
