#pragma once
// The container trajectory, one formula for both backends:
//   y_c(t) = A(tau) sin(omega tau),  tau = t - t_start,  A ramps linearly 0 -> a over ramp_cycles,
// so that the container velocity is continuous when shaking starts. Before start(), y_c = 0.

#include "scene/scene.h"
#include "util/state_archive.h"

namespace shaker {

class ContainerMotion {
 public:
  ContainerMotion() = default;
  explicit ContainerMotion(const VibrationSpec& v);

  void start(double t_start);          ///< shaking begins at t_start (end of settling)
  bool started() const { return started_; }
  double y(double t) const;            ///< container displacement (m)
  double v(double t) const;            ///< container velocity (m/s)
  double a(double t) const;            ///< container acceleration (m/s^2)
  double period() const { return period_; }
  double omega() const { return omega_; }
  double t_start() const { return t_start_; }
  /// The clock (started, t_start); amplitude, frequency and ramp come from the scene.
  void persist(StateArchive& a) { a("started", started_), a("t_start", t_start_); }

 private:
  double amplitude_ = 0, omega_ = 0, period_ = 0, ramp_ = 0, t_start_ = 0;
  bool started_ = false;
};

}  // namespace shaker
