#include "observe/bed_motion.h"

#include <algorithm>
#include <cmath>

namespace shaker {

void BedMotion::begin(const RunContext& ctx) {
  *this = BedMotion();
  mass_ = ctx.bed_mass;
  weight_ = ctx.bed_mass * ctx.gravity;
  dt_ = ctx.dt;
  impulse_scale_ = weight_ * ctx.period;
  const long spc = std::max(1L, ctx.steps_per_cycle);
  min_flight_steps_ = std::max(1L, spc / 360);
  impact_cap_steps_ = std::max(1L, spc / 4);
  smooth_steps_ = std::max(1L, std::lround(kSmoothingDeg * spc / 360.0));
  recent_.assign(smooth_steps_, 0.0);
}

void BedMotion::on_frame(const Frame& f) {
  if (f.step_in_cycle != 0 || !f.state) return;
  double p = 0;
  for (std::size_t i = 0; i < f.state->size(); ++i) p += f.state->m[i] * f.state->vy[i];
  if (!std::isfinite(p)) return;
  if (have_p_ && impulse_scale_ > 0) max_residual_ = std::max(max_residual_, std::abs(p - p_) / impulse_scale_);
  p_ = p;
  have_p_ = true;
  ++anchors_;
}

void BedMotion::on_step(const StepSample& s) {
  const WallLoads& l = *s.loads;
  // Without a frame yet, assume the bed moves with the container (true at phase 0 for Gamma < ~3).
  if (!have_p_) p_ = mass_ * s.container.vy, have_p_ = true;
  const double fy = l[Wall::Floor].fy + l[Wall::Left].fy + l[Wall::Right].fy;
  p_ += (fy - weight_) * dt_;
  u_ = mass_ > 0 ? p_ / mass_ - s.container.vy : 0;
  // The container's mean acceleration over the step, from its velocities (exact for any drive).
  const double a_c = have_vc_ && dt_ > 0 ? (s.container.vy - prev_vc_) / dt_ : 0;
  prev_vc_ = s.container.vy, have_vc_ = true;
  const double excess = l[Wall::Floor].fy - (weight_ + mass_ * a_c);
  landed_ = false;
  if (l[Wall::Floor].contacts == 0) {
    if (state_ != BedWindow::Flight) contact_state_ = state_, flight_run_ = 0;
    state_ = BedWindow::Flight;
    ++flight_run_;
    step_window_ = BedWindow::Flight;
    return;
  }
  if (state_ == BedWindow::Flight) {
    if (flight_run_ >= min_flight_steps_) {
      state_ = BedWindow::Impact, impact_steps_ = 0, landed_ = true, ++landings_, peak_excess_ = 0;
      recent_sum_ = 0;
    } else {
      state_ = contact_state_;  // a brief loss of contact is not a landing
    }
  }
  // The excess is smoothed by a trailing mean over kSmoothingDeg of phase (over the steps since
  // the landing while there are fewer): single grain impacts make the per-step floor force spiky.
  // The impact ends before the first step at which the smoothed excess has fallen to the set
  // fraction of its peak (once it has been positive: while the first grains touch down the floor
  // carries less than the quasi-static load).
  double smoothed = excess;
  if (state_ == BedWindow::Impact) {
    const std::size_t slot = static_cast<std::size_t>(impact_steps_ % smooth_steps_);
    if (impact_steps_ >= smooth_steps_) recent_sum_ -= recent_[slot];
    recent_[slot] = excess, recent_sum_ += excess;
    smoothed = recent_sum_ / static_cast<double>(std::min(impact_steps_ + 1, smooth_steps_));
  }
  if (state_ == BedWindow::Impact && impact_steps_ > 0) {
    if (peak_excess_ > 0 && smoothed <= kImpactEndFraction * peak_excess_) state_ = BedWindow::Rest;
    else if (impact_steps_ >= impact_cap_steps_) state_ = BedWindow::Rest, ++capped_;
  }
  step_window_ = state_;
  if (state_ == BedWindow::Impact) {
    ++impact_steps_;
    peak_excess_ = std::max(peak_excess_, smoothed);
  }
}

}  // namespace shaker
