#include "observe/stability_audit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace shaker {

void StabilityAudit::begin(const RunContext& ctx) {
  ctx_ = ctx;
  const Scene& s = *ctx.scene;
  walls_ = s.container.present;
  wall_height_ = s.container.wall_height;
  inertia_factor_ = s.particles.inertia == Inertia::Disc ? 0.125 : 0.1;
  const double aw = ctx.amplitude * ctx.omega;
  energy_scale_ = 0.5 * ctx.bed_mass * aw * aw + ctx.bed_mass * ctx.gravity * std::max(ctx.settled_height, ctx.d_mean);
  const auto cycles = static_cast<std::size_t>(std::max(0, ctx.measure_cycles) + 1);
  com_sum_.assign(cycles, 0.0);
  ke_sum_.assign(cycles, 0.0);
  frames_in_cycle_.assign(cycles, 0);
}

void StabilityAudit::scan_overlaps(const Frame& f) {
  const ParticleState& s = *f.state;
  const int n = static_cast<int>(s.size());
  const double phase_deg = f.phase * 180 / std::numbers::pi;
  auto note = [&](double frac, int i, int j) {
    if (frac > overlap_.value) overlap_ = {frac, f.cycle, phase_deg, i, j};
  };
  // Sort-and-sweep on x: every pair whose x-intervals [x - r, x + r] meet is tested, so no pair
  // closer than the sum of its radii can be missed, whatever the backend's own structures hold.
  order_.resize(static_cast<std::size_t>(n));
  std::iota(order_.begin(), order_.end(), 0);
  std::sort(order_.begin(), order_.end(), [&](int a, int b) { return s.x[a] - 0.5 * s.d[a] < s.x[b] - 0.5 * s.d[b]; });
  double r_max = 0;
  for (int i = 0; i < n; ++i) r_max = std::max(r_max, 0.5 * s.d[i]);
  for (int a = 0; a < n; ++a) {
    const int i = order_[a];
    const double ri = 0.5 * s.d[i], right = s.x[i] + ri;
    for (int b = a + 1; b < n; ++b) {
      const int j = order_[b];
      if (s.x[j] - 0.5 * s.d[j] > right) break;
      const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
      const double reach = ri + 0.5 * s.d[j];
      if (std::abs(dy) >= reach) continue;
      const double delta = reach - std::sqrt(dx * dx + dy * dy);
      if (delta > 0) note(delta / std::min(s.d[i], s.d[j]), std::min(i, j), std::max(i, j));
    }
  }
  if (!walls_) return;
  const Scene& sc = *ctx_.scene;
  for (int i = 0; i < n; ++i) {
    const double r = 0.5 * s.d[i], h = s.y[i] - f.container.y;
    if (sc.container.floor) note((r - h) / s.d[i], i, -1);
    if (h > wall_height_) continue;  // above the walls: no side-wall face there
    if (sc.container.left) note((r - s.x[i]) / s.d[i], i, -2);
    if (sc.container.right) note((r - (ctx_.width - s.x[i])) / s.d[i], i, -3);
  }
}

void StabilityAudit::on_frame(const Frame& f) {
  if (f.state == nullptr) return;
  const ParticleState& s = *f.state;
  const std::size_t n = s.size();
  ++frames_seen_;
  const double phase_deg = f.phase * 180 / std::numbers::pi;
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.vx[i]) || !std::isfinite(s.vy[i]) ||
        !std::isfinite(s.omega[i])) {
      ++non_finite_;
      return;  // nothing else is meaningful in this frame
    }

  // Escapes: the centre beyond a face means the particle went through it.
  if (walls_) {
    const Scene& sc = *ctx_.scene;
    for (std::size_t i = 0; i < n; ++i) {
      const double h = s.y[i] - f.container.y;
      double beyond = 0;
      if (sc.container.floor && h < 0) beyond = -h;
      if (h <= wall_height_) {
        if (sc.container.left && s.x[i] < 0) beyond = std::max(beyond, -s.x[i]);
        if (sc.container.right && s.x[i] > ctx_.width) beyond = std::max(beyond, s.x[i] - ctx_.width);
      }
      if (beyond > 0) {
        if (escapes_ == 0 || beyond / s.d[i] > escape_.value)
          escape_ = {beyond / s.d[i], f.cycle, phase_deg, static_cast<int>(i), -1};
        ++escapes_;
      }
    }
  }
  scan_overlaps(f);

  // Energy and the per-cycle means.
  double ke = 0, ke_rel = 0, my = 0, mass = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = s.m[i], dv = s.vy[i] - f.container.vy;
    ke += 0.5 * m * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]) + 0.5 * inertia_factor_ * m * s.d[i] * s.d[i] * s.omega[i] * s.omega[i];
    ke_rel += 0.5 * m * (s.vx[i] * s.vx[i] + dv * dv);
    my += m * (s.y[i] - f.container.y);
    mass += m;
  }
  const double com = mass > 0 ? my / mass : 0;
  const double ratio = energy_scale_ > 0 ? (ke + mass * ctx_.gravity * com) / energy_scale_ : 0;
  if (ratio > energy_.value) energy_ = {ratio, f.cycle, phase_deg, -1, -1};
  // The extra frame at the end of the last cycle belongs to no measured cycle.
  if (f.cycle >= 0 && f.cycle < ctx_.measure_cycles) {
    const auto c = static_cast<std::size_t>(f.cycle);
    com_sum_[c] += com;
    ke_sum_[c] += ke_rel;
    ++frames_in_cycle_[c];
  }
}

namespace {

nlohmann::json mean_and_se(const std::vector<double>& v) {
  const double n = static_cast<double>(v.size());
  if (v.empty()) return {{"mean", nullptr}, {"se", nullptr}};
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double se = v.size() > 1 ? std::sqrt(ss / (n - 1) / n) : 0;
  return {{"mean", mean}, {"se", se}};
}

}  // namespace

nlohmann::json StabilityAudit::finish() {
  std::vector<double> com, ke;
  for (std::size_t c = 0; c < frames_in_cycle_.size(); ++c)
    if (frames_in_cycle_[c] > 0) {
      com.push_back(com_sum_[c] / static_cast<double>(frames_in_cycle_[c]) / ctx_.d_mean);
      ke.push_back(ke_sum_[c] / static_cast<double>(frames_in_cycle_[c]));
    }
  auto where = [](const Worst& w) {
    return nlohmann::json{{"value", w.value}, {"cycle", w.cycle}, {"phase_deg", w.phase_deg}, {"particle", w.i},
                          {"partner", w.j}};
  };
  return {{"definition", "docs/stability.md#stability_audit (v1)"},
          {"frames", frames_seen_},
          {"frames_per_cycle", frames_},
          {"non_finite_frames", non_finite_},
          {"escapes", escapes_},
          {"worst_escape_over_d", escapes_ > 0 ? where(escape_) : nlohmann::json(nullptr)},
          {"max_overlap_fraction", overlap_.value},
          {"worst_overlap", where(overlap_)},
          {"overlap_limit", kMaxOverlapFraction},
          {"max_energy_ratio", energy_.value},
          {"worst_energy", where(energy_)},
          {"energy_limit", kMaxEnergyRatio},
          {"energy_scale_J", energy_scale_},
          {"com_over_d", mean_and_se(com)},
          {"ke_rel_J", mean_and_se(ke)},
          {"per_cycle", {{"com_over_d", com}, {"ke_rel_J", ke}}},
          {"status", status()}};
}

std::string StabilityAudit::status() const {
  const bool bad = non_finite_ > 0 || escapes_ > 0 || overlap_.value > kMaxOverlapFraction || energy_.value > kMaxEnergyRatio;
  return bad ? "suspect" : "ok";
}

}  // namespace shaker
