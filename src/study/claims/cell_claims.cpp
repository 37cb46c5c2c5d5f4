// The cell-geometry and trend claims: w and h against the container, the amplitude, friction and
// restitution (Figs. 2 and 3 and the text around them).

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "results/format.h"
#include "results/point_values.h"
#include "results/sweep_series.h"
#include "study/claims/claim_rules.h"

namespace shaker::report {

// ---- w_constant_small_alpha: for α <= 0.2, w/d within 10 ± 3, and |w(2W) - w(W)| / w(W) < 0.2.
ClaimResult w_constant_small_alpha(ClaimContext& ctx) {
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
      V verdict = band_rule(v, c, h, note);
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
        const V verdict = equal_within(rel, 0.2, note);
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

// ---- w_linear_large_alpha: weighted slope of w against W over >= 3 widths at α > 0.2: interval > 0.
ClaimResult w_linear_large_alpha(ClaimContext& ctx) {
  std::vector<ClaimItem> items;
  // Fixed-depth width sweeps (the paper's α > 0.2 series), at least three widths with α > 0.2.
  auto series = sweep_series(
      ctx.rs, width_fields(), [&](int, int p) { return facts(ctx, p).alpha() > 0.2 ? facts(ctx, p).W_over_d : kNaN; },
      [&](int cc, int p) { return cell_quantity_wall_mean(ctx.rs, cc, p, "w_over_d"); }, 3);
  for (const auto& s : series) {
    if (s.config != ctx.config) continue;
    std::vector<double> x;
    std::vector<Combined> y;
    for (const auto& p : s.points)
      if (p.y.defined() && convecting_regime(facts(ctx, p.point))) x.push_back(p.x), y.push_back(p.y);
    if (x.size() < 3) continue;
    std::string note;
    const Combined v = weighted_slope(x, y, note);
    std::string rule_note;
    const V verdict = side_rule(v, 0, +1, rule_note);
    items.push_back(item(ctx, -1, "slope d(w/d)/d(W/d) " + s.label, v, verdict, note + (rule_note.empty() ? "" : "; " + rule_note)));
  }
  ctx.items.insert(ctx.items.end(), items.begin(), items.end());
  return aggregate(items, "width series at α > 0.2 with a cell at ≥ 3 widths");
}

// ---- h_fraction: at the Table 1 scene, h_over_H (each wall) wholly within 0.86 ± 0.05 -> reproduced,
// wholly outside -> not reproduced.
ClaimResult h_fraction(ClaimContext& ctx) {
  double c = 0.86, h = 0.05;
  parse_band(ctx.row.rule, c, h);
  std::vector<ClaimItem> items;
  std::vector<bool> named;
  for (int p : points_of(ctx)) {
    if (!convecting_regime(facts(ctx, p))) continue;
    for (Wall w : {Wall::Left, Wall::Right}) {
      Combined v = cell_quantity(ctx.rs, ctx.config, p, w, "h_over_H");
      if (!v.defined()) continue;
      std::string note;
      const V verdict = band_rule(v, c, h, note);
      items.push_back(item(ctx, p, std::string("h/H ") + wall_name(w), v, verdict, note));
      named.push_back(table1_scene(facts(ctx, p)));
    }
  }
  return judge_named(ctx, items, named, "walls of the Table 1 scene");
}

namespace {

/// A trend along a sweep: the weighted slope's interval on the side of `sign` -> reproduced, on the
/// other side -> not reproduced, containing 0 -> inconclusive.
/// A series is the claim's named one when `named` holds at every point (default: every series).
ClaimResult trend(ClaimContext& ctx, const std::vector<std::string>& fields, const PointNumber& x, const PointReading& y,
                  int sign, const std::string& what, const std::string& axis,
                  const std::function<bool(const SceneFacts&)>& named = nullptr) {
  std::vector<ClaimItem> items;
  std::vector<bool> is_named;
  for (const auto& s : sweep_series(ctx.rs, fields, x, y, 3)) {
    if (s.config != ctx.config) continue;
    std::vector<double> xs;
    std::vector<Combined> ys;
    bool all_named = true;
    for (const auto& p : s.points)
      if (p.y.defined()) xs.push_back(p.x), ys.push_back(p.y), all_named = all_named && (!named || named(facts(ctx, p.point)));
    if (xs.size() < 3) continue;
    std::string note;
    const Combined v = weighted_slope(xs, ys, note);
    std::string rule_note;
    const V verdict = side_rule(v, 0, sign, rule_note);
    items.push_back(item(ctx, -1, "slope d(" + what + ")/d(" + axis + ") " + s.label, v, verdict,
                         note + (rule_note.empty() ? "" : "; " + rule_note)));
    is_named.push_back(all_named);
  }
  return judge_named(ctx, items, is_named, "named sweeps with ≥ 3 defined points");
}

/// The amplitude claims' named sweep: the paper's f = 20 Hz.
bool at_20_hz(const SceneFacts& f) { return std::abs(f.frequency_hz - 20) < 1e-6; }

}  // namespace

ClaimResult j_falls_with_mu_pw(ClaimContext& ctx) {
  return trend(ctx, wall_friction_fields(), [&](int, int p) { return facts(ctx, p).mu_pw; },
               [&](int c, int p) { return wall_mean(ctx.rs, c, p, "J_per_cycle"); }, +1, "J", "μ_pw");
}

namespace {

/// The x of an amplitude trend: the paper's trends are for frictional walls, so μ_pw = 0 points
/// (no convection at any amplitude) are left out.
PointNumber frictional(const ClaimContext& ctx, double SceneFacts::*x) {
  return [&ctx, x](int, int p) { return facts(ctx, p).mu_pw <= 0 ? kNaN : facts(ctx, p).*x; };
}

}  // namespace

// The amplitude trends are judged along the f = 20 Hz amplitude sweep (docs/claims.md).
ClaimResult h_falls_with_amplitude(ClaimContext& ctx) {
  auto y = [&](int c, int p) { return cell_quantity_wall_mean(ctx.rs, c, p, "h_over_H"); };
  return trend(ctx, amplitude_fields(), frictional(ctx, &SceneFacts::a_over_d), y, -1, "h/H", "a/d", at_20_hz);
}

ClaimResult j_rises_with_amplitude(ClaimContext& ctx) {
  auto y = [&](int c, int p) { return wall_mean(ctx.rs, c, p, "J_per_cycle"); };
  return trend(ctx, amplitude_fields(), frictional(ctx, &SceneFacts::a_over_d), y, +1, "J", "a/d", at_20_hz);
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
  // The rule is a conjunction (docs/claims.md): any difference wholly beyond the band refutes it.
  return all_of(items, "comparisons with the μ = 1 point");
}

// ---- w_rises_with_restitution: w(e = 0.8) within 7 ± 1.5 d and Δw = w(0.98) - w(0.8) within 3 ± 1.5 d.
ClaimResult w_rises_with_restitution(ClaimContext& ctx) {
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
    V verdict = band_rule(lo->y, c, h, note);
    items.push_back(item(ctx, lo->point, "w/d at e = 0.8", lo->y, verdict, note));
    if (!hi || !hi->y.defined()) continue;
    Combined d = difference(hi->y, lo->y);
    note.clear();
    verdict = band_rule(d, 3, 1.5, note);
    items.push_back(item(ctx, hi->point, "w(0.98) - w(0.8) [d]", d, verdict, note));
  }
  ctx.items.insert(ctx.items.end(), items.begin(), items.end());
  // Both parts must hold (docs/claims.md): either wholly outside its band refutes the claim.
  return all_of(items, "tests");
}

}  // namespace shaker::report
