// The cell-geometry and trend claims: w and h against the container, the amplitude, friction and
// restitution (Figs. 2 and 3 and the text around them).

#include <algorithm>
#include <cmath>
#include <numeric>

#include "results/format.h"
#include "results/point_values.h"
#include "results/sweep_series.h"
#include "study/claims/claim_rules.h"

namespace shaker::report {

// ---- w_constant_small_alpha: for α <= 0.2, w/d within 10 ± 3, and |w(2W) - w(W)| / w(W) < 0.2.
ClaimResult w_constant_small_alpha(ClaimContext& ctx) {
  const Resolution res = parse_resolution(ctx.row.resolution, 1.5, false);
  double c = 10, h = 3;
  parse_band(ctx.row.rule, c, h);
  const double alpha_max = 0.2 + 1e-9;
  std::vector<ClaimItem> part1, part2;
  for (int p : points_of(ctx)) {
    const SceneFacts& f = facts(ctx, p);
    if (!convecting_regime(f) || !(f.alpha() <= alpha_max)) continue;
    for (Wall w : {Wall::Left, Wall::Right}) {
      Combined v = cell_quantity(ctx.rs, ctx.config, p, w, "w_over_d");
      if (!v.defined()) continue;
      std::string note;
      V verdict = band_rule(v, c, h, tolerance(res, v.value), note);
      part1.push_back(item(ctx, p, std::string("w/d ") + wall_name(w), v, verdict, note));
    }
  }
  // The doubling test, along width sweeps of this configuration at α <= 0.2.
  // Geometry families (a fixed-α width sweep scales H with W) split by α regime.
  auto series = sweep_series(
      ctx.rs, geometry_fields(), [&](int, int p) { return facts(ctx, p).W_over_d; },
      [&](int cc, int p) { return cell_quantity_wall_mean(ctx.rs, cc, p, "w_over_d"); }, 2,
      [&](int, int p) { return alpha_regime(facts(ctx, p)); });
  for (const auto& s : series) {
    if (s.config != ctx.config) continue;
    for (const auto& a : s.points)
      for (const auto& b : s.points) {
        if (!(std::abs(b.x / a.x - 2) < 0.02) || !a.y.defined() || !b.y.defined()) continue;
        if (!(facts(ctx, a.point).alpha() <= alpha_max) || !(facts(ctx, b.point).alpha() <= alpha_max)) continue;
        if (!convecting_regime(facts(ctx, a.point)) || !convecting_regime(facts(ctx, b.point))) continue;
        Combined d = difference(b.y, a.y);
        Combined rel = d;
        rel.value /= a.y.value;
        rel.lo = d.has_interval() ? rel.value - d.half() / std::abs(a.y.value) : kNaN;
        rel.hi = d.has_interval() ? rel.value + d.half() / std::abs(a.y.value) : kNaN;
        std::string note;
        V verdict;
        if (!(a.y.half() <= res.value) || !(b.y.half() <= res.value))
          verdict = V::Inconclusive, note = "a w interval is wider than ±" + fmt(res.value) + " d";
        else verdict = equal_within(rel, 0.2, note);
        part2.push_back(item(ctx, b.point, "(w(2W) - w(W))/w(W) vs " + ctx.rs.points[static_cast<std::size_t>(a.point)].name,
                             rel, verdict, note));
      }
  }
  ctx.items.insert(ctx.items.end(), part1.begin(), part1.end());
  ctx.items.insert(ctx.items.end(), part2.begin(), part2.end());
  ClaimResult r1 = aggregate(part1, "walls at α ≤ 0.2");
  if (r1.verdict == V::NoData) return r1;
  ClaimResult r2 = aggregate(part2, "W-doubling pairs");
  ClaimResult r;
  if (r2.verdict == V::NoData) {
    r.verdict = r1.verdict == V::NotReproduced ? V::NotReproduced : V::Inconclusive;
    r.detail = "w ≈ 10 d: " + std::string(verdict_text(r1.verdict)) + " (" + r1.detail + "); W doubling: no pair at α ≤ 0.2";
    return r;
  }
  if (r1.verdict == V::Reproduced && r2.verdict == V::Reproduced) r.verdict = V::Reproduced;
  else if (r1.verdict == V::NotReproduced || r2.verdict == V::NotReproduced) r.verdict = V::NotReproduced;
  else r.verdict = V::Inconclusive;
  r.detail = "w ≈ 10 d: " + std::string(verdict_text(r1.verdict)) + " (" + r1.detail + "); W doubling: " +
             verdict_text(r2.verdict) + " (" + r2.detail + ")";
  return r;
}

// ---- w_linear_large_alpha: slope of w against W over >= 3 widths at α > 0.2: interval > 0.
ClaimResult w_linear_large_alpha(ClaimContext& ctx) {
  const Resolution res = parse_resolution(ctx.row.resolution, 1.5, false);
  std::vector<ClaimItem> items;
  // Fixed-depth width sweeps (the paper's α > 0.2 series), at least three widths with α > 0.2.
  auto series = sweep_series(
      ctx.rs, width_fields(), [&](int, int p) { return facts(ctx, p).alpha() > 0.2 ? facts(ctx, p).W_over_d : kNaN; },
      [&](int cc, int p) { return cell_quantity_wall_mean(ctx.rs, cc, p, "w_over_d"); }, 3);
  for (const auto& s : series) {
    if (s.config != ctx.config) continue;
    std::vector<double> x, y, h;
    bool wide = false;
    int seeds = 0;
    double cycles = 0;
    for (const auto& p : s.points)
      if (p.y.defined() && convecting_regime(facts(ctx, p.point))) {
        x.push_back(p.x);
        y.push_back(p.y.value);
        h.push_back(p.y.has_interval() ? p.y.half() : kNaN);
        wide = wide || !(p.y.half() <= res.value);
        seeds += p.y.seeds;
        cycles += p.y.cycles;
      }
    if (x.size() < 3) continue;
    const double n = static_cast<double>(x.size());
    const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
    double sxx = 0, sxy = 0, vk = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      sxx += (x[i] - mx) * (x[i] - mx);
      sxy += (x[i] - mx) * (y[i] - my);
    }
    const double slope = sxy / sxx;
    double rss = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double r = y[i] - my - slope * (x[i] - mx);
      rss += r * r;
      const double sd = h[i] / 1.96;  // per-point standard error from its 95 % half-width
      vk += (x[i] - mx) * (x[i] - mx) * sd * sd;
    }
    // The larger of the interval from the points' own intervals and that from the scatter about the line.
    const double half = std::max(1.96 * std::sqrt(vk) / sxx, t975(static_cast<int>(n) - 2) * std::sqrt(rss / (n - 2) / sxx));
    Combined v;
    v.value = slope;
    v.lo = slope - half;
    v.hi = slope + half;
    v.seeds = seeds;
    v.cycles = cycles;
    std::string note;
    V verdict;
    if (!std::isfinite(half)) verdict = V::Inconclusive, note = "no interval";
    else if (wide) verdict = V::Inconclusive, note = "a w interval is wider than ±" + fmt(res.value) + " d";
    else if (v.lo > 0) verdict = V::Reproduced;
    else if (v.hi <= 0) verdict = V::NotReproduced, note = "slope ≤ 0";
    else verdict = V::Inconclusive, note = "slope interval contains 0";
    items.push_back(item(ctx, -1, "slope d(w/d)/d(W/d) " + s.label + " over " + std::to_string(x.size()) + " widths", v, verdict, note));
  }
  ctx.items.insert(ctx.items.end(), items.begin(), items.end());
  return aggregate(items, "width series at α > 0.2 with a cell at ≥ 3 widths");
}

// ---- h_fraction: h_over_H within 0.86 ± 0.05 (each wall with a cell), interval no wider than 0.05.
ClaimResult h_fraction(ClaimContext& ctx) {
  const Resolution res = parse_resolution(ctx.row.resolution, 0.05, false);
  double c = 0.86, h = 0.05;
  parse_band(ctx.row.rule, c, h);
  std::vector<ClaimItem> items;
  for (int p : points_of(ctx)) {
    if (!convecting_regime(facts(ctx, p))) continue;
    for (Wall w : {Wall::Left, Wall::Right}) {
      Combined v = cell_quantity(ctx.rs, ctx.config, p, w, "h_over_H");
      if (!v.defined()) continue;
      std::string note;
      V verdict = band_rule(v, c, h, tolerance(res, v.value), note);
      items.push_back(item(ctx, p, std::string("h/H ") + wall_name(w), v, verdict, note));
    }
  }
  ctx.items.insert(ctx.items.end(), items.begin(), items.end());
  return aggregate(items, "walls with a cell (Γ > 1, μ_pw > 0)");
}

namespace {

/// A monotonic trend along a sweep: Spearman ρ ≥ `rho` (sign +1) or ≤ −`rho` (sign −1) -> reproduced,
/// the opposite sign (or 0) -> not reproduced; a point's interval wider than the resolution -> inconclusive.
ClaimResult trend(ClaimContext& ctx, const std::vector<std::string>& fields, const PointNumber& x, const PointReading& y,
                  int sign, const Resolution& res, const std::string& what, const std::string& axis) {
  const double rho_min = 0.8;
  std::vector<ClaimItem> items;
  for (const auto& s : sweep_series(ctx.rs, fields, x, y, 3)) {
    if (s.config != ctx.config) continue;
    std::vector<double> xs, ys;
    double ymax = 0;
    for (const auto& p : s.points)
      if (p.y.defined()) ymax = std::max(ymax, std::abs(p.y.value));
    bool wide = false;
    Combined v;
    for (const auto& p : s.points) {
      if (!p.y.defined()) continue;
      xs.push_back(p.x);
      ys.push_back(p.y.value);
      wide = wide || !(p.y.half() <= tolerance(res, ymax));
      v.seeds += p.y.seeds;
      v.cycles += p.y.cycles;
    }
    if (xs.size() < 3) continue;
    v.value = spearman(xs, ys);
    std::string note = "Spearman ρ over " + std::to_string(xs.size()) + " points";
    V verdict;
    if (!std::isfinite(v.value)) verdict = V::Inconclusive, note += "; no spread";
    else if (sign * v.value <= 0) verdict = V::NotReproduced;
    else if (wide) verdict = V::Inconclusive, note += "; an interval is wider than the resolution " + res_text(res);
    else if (sign * v.value >= rho_min) verdict = V::Reproduced;
    else verdict = V::Inconclusive, note += "; |ρ| < " + fmt(rho_min);
    items.push_back(item(ctx, -1, "ρ(" + axis + ", " + what + ") " + s.label, v, verdict, note));
  }
  ctx.items.insert(ctx.items.end(), items.begin(), items.end());
  return aggregate(items, "sweeps with ≥ 3 defined points");
}

}  // namespace

ClaimResult j_falls_with_mu_pw(ClaimContext& ctx) {
  return trend(ctx, wall_friction_fields(), [&](int, int p) { return facts(ctx, p).mu_pw; },
               [&](int c, int p) { return wall_mean(ctx.rs, c, p, "J_per_cycle"); }, +1,
               parse_resolution(ctx.row.resolution, 0.2, true), "J", "μ_pw");
}

namespace {

/// Several trends (e.g. against a/d and against a ω) decided together.
ClaimResult both(const ClaimResult& a, const ClaimResult& b, const std::string& na, const std::string& nb) {
  ClaimResult r;
  if (a.verdict == V::NoData && b.verdict == V::NoData) return a;
  if (a.verdict == V::NoData) r.verdict = b.verdict;
  else if (b.verdict == V::NoData) r.verdict = a.verdict;
  else if (a.verdict == b.verdict) r.verdict = a.verdict;
  else if (a.verdict == V::NotReproduced || b.verdict == V::NotReproduced) r.verdict = V::NotReproduced;
  else r.verdict = V::Inconclusive;
  r.detail = na + ": " + verdict_text(a.verdict) + (a.detail.empty() ? "" : " (" + a.detail + ")") + "; " + nb + ": " +
             verdict_text(b.verdict) + (b.detail.empty() ? "" : " (" + b.detail + ")");
  return r;
}

/// The x of an amplitude trend: the paper's trends are for frictional walls, so μ_pw = 0 points
/// (no convection at any amplitude) are left out.
PointNumber frictional(const ClaimContext& ctx, double SceneFacts::*x) {
  return [&ctx, x](int, int p) { return facts(ctx, p).mu_pw <= 0 ? kNaN : facts(ctx, p).*x; };
}

}  // namespace

ClaimResult h_falls_with_amplitude(ClaimContext& ctx) {
  const Resolution res = parse_resolution(ctx.row.resolution, 0.05, false);
  auto y = [&](int c, int p) { return cell_quantity_wall_mean(ctx.rs, c, p, "h_over_H"); };
  ClaimResult a = trend(ctx, amplitude_fields(), frictional(ctx, &SceneFacts::a_over_d), y, -1, res, "h/H", "a/d");
  ClaimResult b = trend(ctx, amplitude_frequency_fields(), frictional(ctx, &SceneFacts::a_omega_m_s), y, -1, res, "h/H", "aω");
  return both(a, b, "vs a/d", "vs aω");
}

ClaimResult j_rises_with_amplitude(ClaimContext& ctx) {
  const Resolution res = parse_resolution(ctx.row.resolution, 0.2, true);
  auto y = [&](int c, int p) { return wall_mean(ctx.rs, c, p, "J_per_cycle"); };
  ClaimResult a = trend(ctx, amplitude_fields(), frictional(ctx, &SceneFacts::a_over_d), y, +1, res, "J", "a/d");
  ClaimResult b = trend(ctx, amplitude_frequency_fields(), frictional(ctx, &SceneFacts::a_omega_m_s), y, +1, res, "J", "aω");
  return both(a, b, "vs a/d", "vs aω");
}

// ---- w_h_insensitive_to_mu: along friction sweeps, every point with μ_pw > 0 has w and h within
// ±1.5 d of the paper-value point (μ_pp = μ_pw = 1, Table 1 as in experiments/baseline.json).
ClaimResult w_h_insensitive_to_mu(ClaimContext& ctx) {
  const Resolution res = parse_resolution(ctx.row.resolution, 1.5, false);
  std::vector<ClaimItem> items;
  const auto pts = points_of(ctx);
  for (int ref : pts) {
    const SceneFacts& f = facts(ctx, ref);
    if (!(f.mu_pw == 1 && f.mu_pp == 1)) continue;
    const std::string key = without_paths(ctx.rs.points[static_cast<std::size_t>(ref)].spec, friction_fields()).dump();
    for (int p : pts) {
      if (p == ref || !(facts(ctx, p).mu_pw > 0)) continue;
      if (without_paths(ctx.rs.points[static_cast<std::size_t>(p)].spec, friction_fields()).dump() != key) continue;
      for (const char* q : {"w_over_d", "h_over_d"}) {
        Combined d = difference(cell_quantity_wall_mean(ctx.rs, ctx.config, p, q), cell_quantity_wall_mean(ctx.rs, ctx.config, ref, q));
        if (!d.defined()) continue;
        std::string note;
        V verdict = equal_within(d, res.value, note);
        items.push_back(item(ctx, p, std::string("Δ") + q + " vs " + ctx.rs.points[static_cast<std::size_t>(ref)].name, d, verdict, note));
      }
    }
  }
  ctx.items.insert(ctx.items.end(), items.begin(), items.end());
  return aggregate(items, "comparisons with the μ = 1 point");
}

// ---- w_rises_with_restitution: w(e = 0.8) within 7 ± 1.5 d and w(0.98) - w(0.8) interval > 0.
ClaimResult w_rises_with_restitution(ClaimContext& ctx) {
  const Resolution res = parse_resolution(ctx.row.resolution, 1.5, false);
  double c = 7, h = 1.5;
  parse_band(ctx.row.rule, c, h);
  std::vector<ClaimItem> items;
  auto near = [](double e, double t) { return std::abs(e - t) < 0.005; };
  for (const auto& s : sweep_series(
           ctx.rs, restitution_fields(), [&](int, int p) { return facts(ctx, p).restitution; },
           [&](int cc, int p) { return cell_quantity_wall_mean(ctx.rs, cc, p, "w_over_d"); })) {
    if (s.config != ctx.config) continue;
    const SeriesPoint *lo = nullptr, *hi = nullptr;
    for (const auto& p : s.points) {
      if (near(p.x, 0.8)) lo = &p;
      if (near(p.x, 0.98)) hi = &p;
    }
    if (!lo || !lo->y.defined()) continue;
    std::string note;
    V verdict = band_rule(lo->y, c, h, res.value, note);
    items.push_back(item(ctx, lo->point, "w/d at e = 0.8", lo->y, verdict, note));
    if (!hi || !hi->y.defined()) continue;
    Combined d = difference(hi->y, lo->y);
    note.clear();
    if (!(hi->y.half() <= res.value)) verdict = V::Inconclusive, note = "w(0.98) interval wider than ±" + fmt(res.value) + " d";
    else if (d.above_zero()) verdict = V::Reproduced;
    else if (d.below_zero()) verdict = V::NotReproduced, note = "w falls";
    else verdict = V::Inconclusive, note = "difference interval contains 0";
    items.push_back(item(ctx, hi->point, "w(0.98) - w(0.8) [d]", d, verdict, note));
  }
  ctx.items.insert(ctx.items.end(), items.begin(), items.end());
  return aggregate(items, "tests");
}

}  // namespace shaker::report
