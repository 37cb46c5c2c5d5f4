#pragma once
// Physical consistency of the wall loads (docs/observables.md, "momentum_closure").
//
// 1. Vertical momentum: over the measured cycles, the impulse of floor plus side walls must equal
//    M g T_total + (P_end - P_start), with P = sum(m vy) from the phase-0 frames:
//        ratio = sum(F_y dt) / (M g T_total + dP)  must be 1 within 0.5 %.
//    (raw_ratio = sum(F_y dt) / (M g T_total) is the plain cycle-mean force over the bed weight.)
// 2. Coulomb: in every phase bin, sum_steps(|fy_L| + |fy_R|) <= mu_pw sum_steps(|fx_L| + |fx_R|)
//    for the side walls and sum_steps |fx_F| <= mu_pw sum_steps |fy_F| for the floor, within 1 %.
// Otherwise status() is "suspect", with the numbers and the reasons in the block.

#include <string>
#include <vector>

#include "observe/block_stats.h"
#include "observe/observer.h"
#include "observe/phase_bins.h"
#include "backend/side_wall_frame.h"
#include "util/state_archive.h"

namespace shaker {

class MomentumClosure : public Observer {
 public:
  static constexpr double kRatioTolerance = 0.005;
  static constexpr double kCoulombTolerance = 0.01;

  explicit MomentumClosure(int bins = kPhaseBins) : bins_(bins) {}
  std::string name() const override { return "momentum_closure"; }
  bool needs_wall_loads() const override { return true; }
  int frames_per_cycle() const override { return 1; }
  void begin(const RunContext& ctx) override;
  void on_step(const StepSample& s) override;
  void on_frame(const Frame& f) override;
  nlohmann::json finish() override;
  std::string status() const override { return status_; }

  void persist(StateArchive& a) override {
    a("impulse", impulse_), a("steps_seen", steps_seen_), a("p", p_);
    a("side_t", side_t_), a("side_n", side_n_), a("floor_t", floor_t_), a("floor_n", floor_n_);
    a("bin_count", bin_count_), a("max_step_side", max_step_side_), a("max_step_floor", max_step_floor_);
    a("status", status_);
  }
 private:
  int bins_;
  RunContext ctx_;
  SideWallFrame left_ = side_wall_frame(ContainerSpec{}, Wall::Left), right_ = side_wall_frame(ContainerSpec{}, Wall::Right);
  bool applicable_ = false;
  long spc_ = 0, cycles_ = 0;
  std::vector<double> impulse_;   ///< [cycle] sum of F_y dt (floor + side walls)
  std::vector<long> steps_seen_;
  std::vector<double> p_;         ///< [cycle 0..C] bed momentum at the phase-0 frame (NaN if none)
  std::vector<double> side_t_, side_n_, floor_t_, floor_n_;  ///< [bin] sums over steps
  std::vector<long> bin_count_;
  double max_step_side_ = 0, max_step_floor_ = 0;  ///< largest per-step tangential/normal ratio
  std::string status_ = "ok";
};

}  // namespace shaker
