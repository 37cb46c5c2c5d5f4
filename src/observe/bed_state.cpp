#include "observe/bed_state.h"

#include <algorithm>
#include <cmath>

#include "observe/bed_period.h"
#include "observe/csv_text.h"

namespace shaker {

void BedState::begin(const RunContext& ctx) {
  const int frames = frames_;
  *this = BedState(frames);
  ctx_ = ctx;
  spc_ = ctx.steps_per_cycle;
  cycles_ = ctx.measure_cycles;
  applicable_ = spc_ > 0 && cycles_ > 0 && frames_ > 0;
  if (!applicable_) return;
  if (ctx.scene && ctx.scene->particles.inertia == Inertia::Disc) inertia_factor_ = 0.125;
  q_.assign(static_cast<std::size_t>(cycles_) * frames_ * kQ, kNaN);
  frame_deg_.resize(frames_);
  for (int j = 0; j < frames_; ++j) {
    const long s = static_cast<long>(std::floor(static_cast<double>(j) * spc_ / frames_));
    frame_deg_[j] = 360.0 * s / spc_;
  }
  scratch_.reserve(static_cast<std::size_t>(std::max(0, ctx.particles)));
  min_flight_steps_ = std::max(1L, spc_ / 360);
  best_len_.assign(cycles_, 0.0);
  takeoff_deg_.assign(cycles_, kNaN);
  landing_deg_.assign(cycles_, kNaN);
  bin_steps_ = steps_per_phase_bin(spc_, kPhaseBins);
  contact_steps_.assign(kPhaseBins, 0.0);
}

void BedState::on_frame(const Frame& f) {
  if (!applicable_ || !f.state || f.cycle < 0 || f.cycle >= cycles_) return;
  // The frame index from the schedule step = floor(j spc / F): j = ceil(step F / spc).
  const long j = (f.step_in_cycle * frames_ + spc_ - 1) / spc_;
  if (j < 0 || j >= frames_) return;
  const ParticleState& s = *f.state;
  const double yc = f.container.y, vc = f.container.vy;
  double m = 0, my = 0, p = 0, ke = 0, ke_rel = 0;
  scratch_.clear();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s.y[i]) || !std::isfinite(s.vy[i])) continue;
    const double mi = s.m[i], y = s.y[i] - yc, vr = s.vy[i] - vc;
    const double rot = 0.5 * inertia_factor_ * mi * s.d[i] * s.d[i] * s.omega[i] * s.omega[i];
    m += mi, my += mi * y, p += mi * s.vy[i];
    ke += 0.5 * mi * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]) + rot;
    ke_rel += 0.5 * mi * (s.vx[i] * s.vx[i] + vr * vr) + rot;
    scratch_.push_back(y + 0.5 * s.d[i]);
  }
  if (scratch_.empty() || m <= 0) return;
  const std::size_t k = static_cast<std::size_t>(std::ceil(0.95 * scratch_.size())) - 1;
  std::nth_element(scratch_.begin(), scratch_.begin() + k, scratch_.end());
  double* q = &q_[(static_cast<std::size_t>(f.cycle) * frames_ + j) * kQ];
  q[Height] = scratch_[k];
  q[Com] = my / m;
  q[Vrel] = p / m - vc;
  q[Ke] = ke;
  q[KeRel] = ke_rel;
}

void BedState::on_step(const StepSample& s) {
  if (!applicable_ || !s.loads || s.cycle < 0 || s.cycle >= cycles_) return;
  const long k = s.step_in_cycle, global = s.cycle * spc_ + k;
  const double mid_deg = (k - 0.5) * 360.0 / spc_;
  const bool contact = (*s.loads)[Wall::Floor].contacts > 0;
  if (contact) contact_steps_[phase_bin_of_step(k, spc_, kPhaseBins)] += 1;
  if (!contact && !in_flight_) {
    in_flight_ = true;
    flight_known_ = steps_ > 0;  // a flight under way when measuring starts has no known take-off
    flight_start_ = global, flight_cycle_ = s.cycle, flight_start_deg_ = mid_deg;
  } else if (contact && in_flight_) {
    in_flight_ = false;
    const double len = static_cast<double>(global - flight_start_);
    if (flight_known_ && len >= min_flight_steps_ && len > best_len_[flight_cycle_]) {
      best_len_[flight_cycle_] = len;
      takeoff_deg_[flight_cycle_] = flight_start_deg_;
      landing_deg_[flight_cycle_] = mid_deg;
    }
  }
  ++steps_;
}

nlohmann::json BedState::finish() {
  nlohmann::json j;
  j["applicable"] = applicable_;
  if (!applicable_) {
    j["reason"] = "no vibration cycles (static scene)";
    return j;
  }
  const double d = ctx_.d_mean > 0 ? ctx_.d_mean : kNaN;
  // Cycles with every frame present.
  std::vector<long> done;
  for (long c = 0; c < cycles_; ++c) {
    bool all = true;
    for (int f = 0; f < frames_; ++f) all = all && std::isfinite(q_[(c * frames_ + f) * kQ]);
    if (all) done.push_back(c);
  }
  auto series = [&](auto fn) {
    std::vector<double> v;
    for (long c : done) v.push_back(fn(c));
    return v;
  };
  auto at = [&](long c, int f, int q) { return q_[(static_cast<std::size_t>(c) * frames_ + f) * kQ + q]; };
  const char* qname[kQ] = {"height_m", "com_m", "com_vy_rel_m_s", "ke_J", "ke_rel_J"};
  std::vector<double> profile[kQ];
  for (int q = 0; q < kQ; ++q) {
    profile[q].resize(frames_);
    for (int f = 0; f < frames_; ++f) profile[q][f] = block_mean(series([&](long c) { return at(c, f, q); })).value;
  }
  Estimate mean[kQ];
  for (int q = 0; q < kQ; ++q) {
    mean[q] = block_mean(series([&](long c) {
      double s = 0;
      for (int f = 0; f < frames_; ++f) s += at(c, f, q);
      return s / frames_;
    }));
  }
  const Estimate h0 = block_mean(series([&](long c) { return at(c, 0, Height); }));
  const Estimate takeoff = block_circular_mean_deg(takeoff_deg_);
  const Estimate landing = block_circular_mean_deg(landing_deg_);
  std::vector<double> flight_deg(cycles_, kNaN), has_flight(cycles_, kNaN);
  for (long c = 0; c < cycles_; ++c) {
    if (std::isfinite(takeoff_deg_[c])) flight_deg[c] = best_len_[c] * 360.0 / spc_;
    // Every cycle but the last can be judged (a flight starting in the last one may end after it).
    if (c + 1 < cycles_ || std::isfinite(takeoff_deg_[c])) has_flight[c] = std::isfinite(takeoff_deg_[c]) ? 1 : 0;
  }
  const Estimate flight = block_mean(flight_deg), frac = block_mean(has_flight);
  std::vector<double> phase0_com(cycles_, kNaN);
  for (long c : done) phase0_com[c] = at(c, 0, Com);
  const BedPeriod period = bed_period(phase0_com, d);

  j["definition"] = "docs/observables.md#bed_state (v2.1)";
  j["cycles"] = static_cast<long>(done.size());
  j["frames_per_cycle"] = frames_;
  j["phase_deg"] = frame_deg_;
  for (int q = 0; q < kQ; ++q) j["profile"][qname[q]] = num_array(profile[q]);
  std::vector<double> hd(frames_), cd(frames_);
  for (int f = 0; f < frames_; ++f) hd[f] = profile[Height][f] / d, cd[f] = profile[Com][f] / d;
  j["profile"]["height_over_d"] = num_array(hd);
  j["profile"]["com_over_d"] = num_array(cd);
  const char* sname[kQ] = {"height_mean_m", "com_mean_m", "com_vy_rel_mean_m_s", "ke_mean_J", "ke_rel_mean_J"};
  for (int q = 0; q < kQ; ++q) {
    j[sname[q]] = num(mean[q].value);
    j["ci95"][sname[q]] = interval_json(mean[q]);
  }
  j["height_mean_over_d"] = num(mean[Height].value / d);
  j["height_phase0_m"] = num(h0.value);
  j["height_phase0_over_d"] = num(h0.value / d);
  j["ci95"]["height_phase0_m"] = interval_json(h0);
  j["takeoff_phase_deg"] = num(takeoff.value);
  j["landing_phase_deg"] = num(landing.value);
  j["flight_deg"] = num(flight.value);
  j["cycles_with_flight_fraction"] = num(frac.value);
  j["ci95"]["takeoff_phase_deg"] = interval_json(takeoff);
  j["ci95"]["landing_phase_deg"] = interval_json(landing);
  j["ci95"]["flight_deg"] = interval_json(flight);
  j["ci95"]["cycles_with_flight_fraction"] = interval_json(frac);
  j["period_cycles"] = period.period_cycles;
  j["period"] = {{"phase0_com_lag1_autocorrelation", num(period.lag1_autocorrelation)},
                 {"phase0_com_alternation_over_d", num(period.alternation_over_d)},
                 {"cycle_pairs", period.cycles},
                 {"rule", "period 2 where the lag-1 autocorrelation of the phase-0 centre-of-mass height is below -0.5 "
                          "and it alternates by at least 0.05 d"}};
  if (ctx_.gravity > 0 && ctx_.amplitude > 0 && ctx_.omega > 0) {
    const double gamma = ctx_.amplitude * ctx_.omega * ctx_.omega / ctx_.gravity;
    j["gamma"] = gamma;
    // The single-particle (inelastic-ball) prediction for comparison: take-off at arcsin(1/Gamma).
    j["takeoff_phase_rigid_deg"] = gamma >= 1 ? num(std::asin(1 / gamma) * 180 / 3.141592653589793) : nullptr;
  }
  std::vector<double> cf(kPhaseBins);
  const double nd = static_cast<double>(std::max(1L, steps_ / std::max(1L, spc_)));
  for (int b = 0; b < kPhaseBins; ++b) cf[b] = contact_steps_[b] / (std::max(1L, bin_steps_[b]) * nd);
  j["floor_contact_phase_deg"] = phase_bin_centres_deg(kPhaseBins);
  j["floor_contact_fraction"] = num_array(cf);
  j["file"] = "bed_state.csv";

  CsvText csv({"phase_deg", "height_m", "com_m", "com_vy_rel_m_s", "ke_J", "ke_rel_J"});
  for (int f = 0; f < frames_; ++f)
    csv.row({frame_deg_[f], profile[0][f], profile[1][f], profile[2][f], profile[3][f], profile[4][f]});
  csv_ = csv.str();
  return j;
}

std::vector<std::pair<std::string, std::string>> BedState::files() const {
  if (csv_.empty()) return {};
  return {{"bed_state.csv", csv_}};
}

}  // namespace shaker
