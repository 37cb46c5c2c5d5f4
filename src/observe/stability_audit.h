#pragma once
// Independent stability oracle (docs/stability.md, "stability_audit"): scans saved frames of the
// particle state for what a numerically broken run looks like, without trusting the backend's own
// guards or neighbour structures:
//   - non-finite positions or velocities;
//   - overlaps, by a brute-force sort-and-sweep over all pairs and every wall face;
//   - escapes: a centre below the floor face, or beyond a side-wall face below the wall's top;
//   - energy: (KE_lab + rotational KE + M g (y_com - y_floor)) / (1/2 M (a omega)^2 + M g H), the
//     bed's mechanical energy in units of what the container can give it and what it has at rest;
//   - per-cycle means of the centre-of-mass height above the floor and of the kinetic energy relative
//     to the container, for the half-step rerun (compared by the stability command).
// A limit exceeded makes status() "suspect"; the numbers are in the block either way.

#include <vector>

#include "observe/observer.h"
#include "util/state_archive.h"

namespace shaker {

class StabilityAudit : public Observer {
 public:
  static constexpr double kMaxOverlapFraction = 0.1;  ///< overlap / smaller diameter (= the native guard default)
  static constexpr double kMaxEnergyRatio = 20;

  explicit StabilityAudit(int frames = 12) : frames_(frames) {}
  std::string name() const override { return "stability_audit"; }
  int frames_per_cycle() const override { return frames_; }
  void begin(const RunContext& ctx) override;
  void on_frame(const Frame& f) override;
  nlohmann::json finish() override;
  std::string status() const override;

  void persist(StateArchive& a) override {
    a("frames_seen", frames_seen_), a("non_finite", non_finite_), a("escapes", escapes_);
    const auto worst = [&](const char* name, Worst& w) {
      a.nest(name, [&](StateArchive& s) { s("value", w.value), s("cycle", w.cycle), s("phase_deg", w.phase_deg), s("i", w.i), s("j", w.j); });
    };
    worst("overlap", overlap_), worst("energy", energy_), worst("escape", escape_);
    a("com_sum", com_sum_), a("ke_sum", ke_sum_), a("frames_in_cycle", frames_in_cycle_);
  }
 private:
  struct Worst {
    double value = 0;
    long cycle = -1;
    double phase_deg = 0;
    int i = -1;
    int j = -1;            ///< partner index, or -1 floor, -2 left wall, -3 right wall
  };
  void scan_overlaps(const Frame& f);

  int frames_;
  RunContext ctx_;
  bool walls_ = false;
  double inertia_factor_ = 0.1, wall_height_ = 0, energy_scale_ = 0;
  long frames_seen_ = 0, non_finite_ = 0, escapes_ = 0;
  Worst overlap_, energy_, escape_;
  std::vector<int> order_;
  std::vector<double> com_sum_, ke_sum_;
  std::vector<long> frames_in_cycle_;
};

}  // namespace shaker
