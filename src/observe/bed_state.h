#pragma once
// The bed's state against phase (docs/observables.md, "bed_state"): height (95th percentile of
// the particle tops above the floor), centre of mass and its velocity relative to the container,
// kinetic energy, from 72 frames per cycle; take-off and landing phases from the floor contacts of
// every step (the longest flight that starts in each cycle).

#include <string>
#include <utility>
#include <vector>

#include "observe/block_stats.h"
#include "observe/observer.h"
#include "observe/phase_bins.h"
#include "util/state_archive.h"

namespace shaker {

class BedState : public Observer {
 public:
  explicit BedState(int frames = 72) : frames_(frames) {}
  std::string name() const override { return "bed_state"; }
  bool needs_wall_loads() const override { return true; }
  int frames_per_cycle() const override { return frames_; }
  void begin(const RunContext& ctx) override;
  void on_step(const StepSample& s) override;
  void on_frame(const Frame& f) override;
  nlohmann::json finish() override;
  std::vector<std::pair<std::string, std::string>> files() const override;

  void persist(StateArchive& a) override {
    a("q", q_), a("frame_deg", frame_deg_), a("in_flight", in_flight_), a("flight_known", flight_known_);
    a("flight_start", flight_start_), a("flight_cycle", flight_cycle_), a("flight_start_deg", flight_start_deg_);
    a("best_len", best_len_), a("takeoff_deg", takeoff_deg_), a("landing_deg", landing_deg_);
    a("contact_steps", contact_steps_), a("bin_steps", bin_steps_), a("steps", steps_);
  }
 private:
  enum Q { Height = 0, Com = 1, Vrel = 2, Ke = 3, KeRel = 4 };
  static constexpr int kQ = 5;

  int frames_;
  RunContext ctx_;
  bool applicable_ = false;
  long spc_ = 0, cycles_ = 0;
  double inertia_factor_ = 0.1;       ///< I = factor m d^2
  std::vector<double> q_;             ///< [cycle][frame][Q]
  std::vector<double> frame_deg_;     ///< phase of frame j (deg)
  std::vector<double> scratch_;
  // Flight tracking from floor contacts.
  bool in_flight_ = false, flight_known_ = false;
  long flight_start_ = 0, flight_cycle_ = 0;
  double flight_start_deg_ = 0;
  long min_flight_steps_ = 1;
  std::vector<double> best_len_, takeoff_deg_, landing_deg_;
  std::vector<double> contact_steps_;  ///< [bin] steps with floor contact
  std::vector<long> bin_steps_;
  long steps_ = 0;
  std::string csv_;
};

}  // namespace shaker
