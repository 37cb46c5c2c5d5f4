#include "observe/momentum_closure.h"

#include <algorithm>
#include <cmath>

namespace shaker {

void MomentumClosure::begin(const RunContext& ctx) {
  const int bins = bins_;
  *this = MomentumClosure(bins);
  ctx_ = ctx;
  if (ctx.scene) left_ = side_wall_frame(ctx.scene->container, Wall::Left), right_ = side_wall_frame(ctx.scene->container, Wall::Right);
  spc_ = ctx.steps_per_cycle;
  cycles_ = ctx.measure_cycles;
  applicable_ = spc_ > 0 && cycles_ > 0 && ctx.bed_mass * ctx.gravity > 0 && bins_ > 0;
  if (!applicable_) return;
  impulse_.assign(cycles_, 0.0);
  steps_seen_.assign(cycles_, 0);
  p_.assign(cycles_ + 1, kNaN);
  side_t_.assign(bins_, 0.0), side_n_.assign(bins_, 0.0), floor_t_.assign(bins_, 0.0), floor_n_.assign(bins_, 0.0);
  bin_count_.assign(bins_, 0);
}

void MomentumClosure::on_frame(const Frame& f) {
  if (!applicable_ || f.step_in_cycle != 0 || !f.state || f.cycle < 0 || f.cycle > cycles_) return;
  double p = 0;
  for (std::size_t i = 0; i < f.state->size(); ++i) p += f.state->m[i] * f.state->vy[i];
  p_[f.cycle] = p;
}

void MomentumClosure::on_step(const StepSample& s) {
  if (!applicable_ || !s.loads || s.cycle < 0 || s.cycle >= cycles_) return;
  const WallLoads& l = *s.loads;
  const WallLoad &F = l[Wall::Floor], &L = l[Wall::Left], &R = l[Wall::Right];
  impulse_[s.cycle] += (F.fy + L.fy + R.fy) * ctx_.dt;
  ++steps_seen_[s.cycle];
  const int b = phase_bin_of_step(s.step_in_cycle, spc_, bins_);
  // The Coulomb check is in each wall's own frame (along and normal to a leaning wall).
  const double lt = along(left_, L), ln = normal(left_, L), rt = along(right_, R), rn = normal(right_, R);
  side_t_[b] += std::abs(lt) + std::abs(rt);
  side_n_[b] += std::abs(ln) + std::abs(rn);
  floor_t_[b] += std::abs(F.fx);
  floor_n_[b] += std::abs(F.fy);
  ++bin_count_[b];
  // Per-step ratios, where the normal load is not negligible (diagnostic only).
  const double small = 1e-3 * ctx_.bed_mass * ctx_.gravity;
  for (const auto& [t, n] : {std::pair{lt, ln}, std::pair{rt, rn}})
    if (std::abs(n) > small) max_step_side_ = std::max(max_step_side_, std::abs(t) / std::abs(n));
  if (std::abs(F.fy) > small) max_step_floor_ = std::max(max_step_floor_, std::abs(F.fx) / std::abs(F.fy));
}

nlohmann::json MomentumClosure::finish() {
  nlohmann::json j;
  j["applicable"] = applicable_;
  if (!applicable_) {
    j["reason"] = "no vibration cycles (static scene) or no bed weight";
    j["status"] = status_;
    return j;
  }
  const double Mg = ctx_.bed_mass * ctx_.gravity, T = spc_ * ctx_.dt;
  std::vector<double> num_c, den_c, raw_den_c;
  double I = 0, Ttot = 0;
  long with_dp = 0, complete = 0;
  for (long c = 0; c < cycles_; ++c) {
    if (steps_seen_[c] != spc_) continue;
    ++complete;
    I += impulse_[c], Ttot += T;
    const double dp = p_[c + 1] - p_[c];
    num_c.push_back(impulse_[c]);
    raw_den_c.push_back(Mg * T);
    den_c.push_back(std::isfinite(dp) ? Mg * T + dp : kNaN);
    if (std::isfinite(dp)) ++with_dp;
  }
  // The whole run: momentum from the first and the last frame of the complete cycles.
  long first = -1, last = -1;
  for (long c = 0; c < cycles_; ++c)
    if (steps_seen_[c] == spc_) {
      if (first < 0) first = c;
      last = c;
    }
  const bool contiguous = first >= 0 && last - first + 1 == complete;
  const double dP = contiguous ? p_[last + 1] - p_[first] : kNaN;
  const bool accounted = std::isfinite(dP);
  const double ratio = Ttot > 0 ? I / (Mg * Ttot + (accounted ? dP : 0.0)) : kNaN;
  const double raw = Ttot > 0 ? I / (Mg * Ttot) : kNaN;
  const Estimate r_est = block_ratio(num_c, den_c), raw_est = block_ratio(num_c, raw_den_c);

  // Coulomb in every phase bin.
  const double mu = ctx_.mu_pw;
  double worst_side = 0, worst_floor = 0, side_ratio_max = 0, floor_ratio_max = 0;
  int worst_side_bin = -1, worst_floor_bin = -1;
  bool coulomb_ok = true;
  for (int b = 0; b < bins_; ++b) {
    const double abs_tol = 1e-6 * Mg * bin_count_[b];
    auto excess = [&](double t, double n) { return t - (mu * n * (1 + kCoulombTolerance) + abs_tol); };
    const double es = excess(side_t_[b], side_n_[b]), ef = excess(floor_t_[b], floor_n_[b]);
    if (side_n_[b] > 0) side_ratio_max = std::max(side_ratio_max, side_t_[b] / side_n_[b]);
    if (floor_n_[b] > 0) floor_ratio_max = std::max(floor_ratio_max, floor_t_[b] / floor_n_[b]);
    if (worst_side_bin < 0 || es > worst_side) worst_side = es, worst_side_bin = b;
    if (worst_floor_bin < 0 || ef > worst_floor) worst_floor = ef, worst_floor_bin = b;
    if (es > 0 || ef > 0) coulomb_ok = false;
  }
  std::vector<std::string> reasons;
  if (!std::isfinite(ratio) || std::abs(ratio - 1) > kRatioTolerance) {
    reasons.push_back("vertical momentum does not close: impulse / (M g T + dP) = " + std::to_string(ratio) +
                      " (tolerance " + std::to_string(kRatioTolerance) + ")");
  }
  if (!coulomb_ok) {
    reasons.push_back("Coulomb bound exceeded in a phase bin: max side |fy|/|fx| = " + std::to_string(side_ratio_max) +
                      ", floor |fx|/|fy| = " + std::to_string(floor_ratio_max) + ", mu_pw = " + std::to_string(mu));
  }
  status_ = reasons.empty() ? "ok" : "suspect";

  const std::vector<double> centres = phase_bin_centres_deg(bins_);
  j["definition"] = "docs/observables.md#momentum_closure (v1)";
  j["status"] = status_;
  j["reasons"] = reasons;
  j["cycles"] = complete;
  j["bed_weight_N"] = Mg;
  j["ratio"] = num(ratio);
  j["raw_ratio"] = num(raw);
  j["momentum_change_accounted"] = accounted;
  j["momentum_change_Ns"] = num(dP);
  j["momentum_change_over_MgT"] = num(accounted ? dP / (Mg * Ttot) : kNaN);
  j["cycles_with_frames"] = with_dp;
  j["tolerance"] = kRatioTolerance;
  j["ci95"]["ratio"] = interval_json(r_est);
  j["ci95"]["raw_ratio"] = interval_json(raw_est);
  j["coulomb"] = {{"mu_pw", mu},
                  {"tolerance", kCoulombTolerance},
                  {"ok", coulomb_ok},
                  {"max_side_tangential_over_normal", side_ratio_max},
                  {"max_floor_tangential_over_normal", floor_ratio_max},
                  {"max_side_tangential_over_mu_normal", mu > 0 ? num(side_ratio_max / mu) : nullptr},
                  {"max_floor_tangential_over_mu_normal", mu > 0 ? num(floor_ratio_max / mu) : nullptr},
                  {"worst_side_phase_deg", worst_side_bin >= 0 ? num(centres[worst_side_bin]) : nullptr},
                  {"worst_floor_phase_deg", worst_floor_bin >= 0 ? num(centres[worst_floor_bin]) : nullptr},
                  {"max_step_side_tangential_over_normal", max_step_side_},
                  {"max_step_floor_tangential_over_normal", max_step_floor_}};
  return j;
}

}  // namespace shaker
