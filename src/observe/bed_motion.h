#pragma once
// The bed's vertical motion relative to the container, step by step, from the wall loads alone
// (docs/observables.md, "Bed motion and windows").
//
// Newton for the whole bed: dP/dt = F_floor,y + F_left,y + F_right,y - M g, so with the mean force
// of each step, P_k = P_{k-1} + (sum F_y - M g) dt is exact for a backend whose loads are the
// impulses of the step divided by dt. P is re-anchored to sum(m vy) at every phase-0 frame, which
// also bounds any drift of a backend whose loads are only approximately the step mean. The relative
// velocity is u = P / M - v_container.
//
// Each step is classified into one window:
//   flight : no particle touches the floor at the end of the step;
//   impact : from a landing (first floor contact after a flight of >= 1 degree of phase) until the
//            floor-force transient has decayed: up to the first step at which the floor's excess
//            over the quasi-static load, F_floor - M (g + a_container), smoothed by a trailing
//            mean over 2 degrees of phase, has fallen to 10 % of its peak since the landing (so
//            the window holds the whole force peak); capped at 90 degrees of phase;
//   rest   : every other step with floor contact.

#include <vector>

#include "observe/observer.h"
#include "util/state_archive.h"

namespace shaker {

enum class BedWindow { Flight = 0, Impact = 1, Rest = 2 };
inline constexpr int kBedWindows = 3;
inline const char* window_name(BedWindow w) {
  return w == BedWindow::Flight ? "flight" : w == BedWindow::Impact ? "impact" : "rest";
}

class BedMotion {
 public:
  void begin(const RunContext& ctx);
  /// Re-anchors the momentum at phase-0 frames (step_in_cycle == 0); other frames are ignored.
  void on_frame(const Frame& f);
  /// Advances by one step; `s.loads` must be non-null.
  void on_step(const StepSample& s);

  BedWindow window() const { return step_window_; }  ///< window of the last step
  double u() const { return u_; }                    ///< bed COM vy minus container vy after the step (m/s)
  bool landed() const { return landed_; }            ///< the last step was a landing
  long landings() const { return landings_; }
  long capped_impacts() const { return capped_; }
  long anchors() const { return anchors_; }
  /// Largest |P_frame - P_integrated| at a re-anchoring, relative to M g T (0 when never re-anchored).
  double max_anchor_residual() const { return max_residual_; }
  /// Fraction of the impact's peak floor excess at which the impact ends.
  static constexpr double kImpactEndFraction = 0.1;
  /// Phase span (degrees) of the trailing mean that smooths the floor excess.
  static constexpr double kSmoothingDeg = 2.0;

  void persist(StateArchive& a) {
    a("mass", mass_), a("weight", weight_), a("dt", dt_), a("impulse_scale", impulse_scale_);
    a("prev_vc", prev_vc_), a("have_vc", have_vc_), a("peak_excess", peak_excess_), a("smooth_steps", smooth_steps_);
    a("recent", recent_), a("recent_sum", recent_sum_), a("min_flight_steps", min_flight_steps_);
    a("impact_cap_steps", impact_cap_steps_), a("p", p_), a("have_p", have_p_), a("u", u_);
    a("state", state_), a("contact_state", contact_state_), a("step_window", step_window_);
    a("flight_run", flight_run_), a("impact_steps", impact_steps_), a("landed", landed_);
    a("landings", landings_), a("capped", capped_), a("anchors", anchors_), a("max_residual", max_residual_);
  }
 private:
  double mass_ = 0, weight_ = 0, dt_ = 0, impulse_scale_ = 0;
  double prev_vc_ = 0;
  bool have_vc_ = false;
  double peak_excess_ = 0;
  long smooth_steps_ = 1;
  std::vector<double> recent_;  ///< the last smooth_steps_ excesses of the impact (ring)
  double recent_sum_ = 0;
  long min_flight_steps_ = 1, impact_cap_steps_ = 1;
  double p_ = 0;
  bool have_p_ = false;
  double u_ = 0;
  BedWindow state_ = BedWindow::Rest, contact_state_ = BedWindow::Rest, step_window_ = BedWindow::Rest;
  long flight_run_ = 0, impact_steps_ = 0;
  bool landed_ = false;
  long landings_ = 0, capped_ = 0, anchors_ = 0;
  double max_residual_ = 0;
};

}  // namespace shaker
