#include "scene/container_motion.h"

#include <cmath>
#include <numbers>

namespace shaker {

ContainerMotion::ContainerMotion(const VibrationSpec& v) {
  if (!v.active()) return;
  amplitude_ = v.amplitude;
  omega_ = 2 * std::numbers::pi * v.frequency;
  period_ = 1.0 / v.frequency;
  ramp_ = v.ramp_cycles * period_;
}

void ContainerMotion::start(double t_start) {
  if (omega_ <= 0) return;
  t_start_ = t_start;
  started_ = true;
}

double ContainerMotion::y(double t) const {
  if (!started_ || t <= t_start_) return 0;
  double tau = t - t_start_;
  double A = (ramp_ > 0 && tau < ramp_) ? amplitude_ * tau / ramp_ : amplitude_;
  return A * std::sin(omega_ * tau);
}

double ContainerMotion::v(double t) const {
  if (!started_ || t <= t_start_) return 0;
  double tau = t - t_start_;
  bool ramping = ramp_ > 0 && tau < ramp_;
  double A = ramping ? amplitude_ * tau / ramp_ : amplitude_;
  double dA = ramping ? amplitude_ / ramp_ : 0;
  return dA * std::sin(omega_ * tau) + A * omega_ * std::cos(omega_ * tau);
}

double ContainerMotion::a(double t) const {
  if (!started_ || t <= t_start_) return 0;
  double tau = t - t_start_;
  bool ramping = ramp_ > 0 && tau < ramp_;
  double A = ramping ? amplitude_ * tau / ramp_ : amplitude_;
  double dA = ramping ? amplitude_ / ramp_ : 0;
  return 2 * dA * omega_ * std::cos(omega_ * tau) - A * omega_ * omega_ * std::sin(omega_ * tau);
}

}  // namespace shaker
