// The Fig. 4 mechanism claims: the side-wall drag points down, the downward impulse outweighs the
// upward one, wall collisions start mostly while the bed rises, and a frictionless wall stops the cell.

#include <algorithm>
#include <cmath>
#include <numeric>

#include "results/format.h"
#include "results/point_values.h"
#include "results/sweep_series.h"
#include "study/claims/claim_rules.h"

namespace shaker::report {

// ---- drag_down: net_tangential_N entirely < 0 -> reproduced, entirely > 0 -> not; half-width <= 50 % |value|.
ClaimResult drag_down(ClaimContext& ctx) {
  const Resolution res = parse_resolution(ctx.row.resolution, 0.5, true);
  std::vector<ClaimItem> items;
  for (int p : points_of(ctx)) {
    if (!convecting_regime(facts(ctx, p))) continue;
    Combined v = combined(ctx.rs, ctx.config, p, ws("net_tangential_N"));
    if (!v.defined()) continue;
    std::string note;
    V verdict;
    if (!v.has_interval()) verdict = V::Inconclusive, note = "no interval";
    else if (v.half() > tolerance(res, v.value))
      verdict = V::Inconclusive, note = "half-width " + fmt(v.half()) + " N > " + res_text(res) + " of |value|";
    else if (v.below_zero()) verdict = V::Reproduced;
    else if (v.above_zero()) verdict = V::NotReproduced, note = "net drag upward";
    else verdict = V::Inconclusive, note = "interval contains 0";
    items.push_back(item(ctx, p, "net_tangential_N [N]", v, verdict, note));
  }
  ctx.items.insert(ctx.items.end(), items.begin(), items.end());
  return aggregate(items, "points (Γ > 1, μ_pw > 0)");
}

// ---- impulse_asymmetry: impulse_down > impulse_up with disjoint intervals; ratio half-width <= 20 %.
ClaimResult impulse_asymmetry(ClaimContext& ctx) {
  const Resolution res = parse_resolution(ctx.row.resolution, 0.2, true);
  std::vector<ClaimItem> items;
  for (int p : points_of(ctx)) {
    if (!convecting_regime(facts(ctx, p))) continue;
    Combined down = combined(ctx.rs, ctx.config, p, ws("impulse_down_Ns"));
    Combined up = combined(ctx.rs, ctx.config, p, ws("impulse_up_Ns"));
    Combined ratio = combined(ctx.rs, ctx.config, p, ws("down_up_ratio"));
    if (!down.defined() || !up.defined()) continue;
    std::string note;
    V verdict;
    if (!down.has_interval() || !up.has_interval()) verdict = V::Inconclusive, note = "no interval";
    else if (ratio.has_interval() && ratio.half() > tolerance(res, ratio.value))
      verdict = V::Inconclusive, note = "ratio half-width " + fmt(ratio.half()) + " > " + res_text(res) + " of the ratio";
    else if (down.lo > up.hi) verdict = V::Reproduced;
    else if (down.hi < up.lo) verdict = V::NotReproduced, note = "upward impulse larger";
    else verdict = V::Inconclusive, note = "intervals overlap";
    items.push_back(item(ctx, p, "down_up_ratio", ratio.defined() ? ratio : difference(down, up), verdict,
                         note + (note.empty() ? "" : "; ") + "down " + fmt_interval(down) + ", up " + fmt_interval(up) + " N s"));
  }
  ctx.items.insert(ctx.items.end(), items.begin(), items.end());
  return aggregate(items, "points (Γ > 1, μ_pw > 0)");
}

// ---- onsets_rising: onsets_rising > onsets_falling with disjoint intervals, each within ±20 %.
ClaimResult onsets_rising(ClaimContext& ctx) {
  const Resolution res = parse_resolution(ctx.row.resolution, 0.2, true);
  // The rule names the per-cycle counts; a rule written with the rates (per_s) uses those.
  const bool rates = ctx.row.rule.find("per_s") != std::string::npos;
  const std::string unit = rates ? "_per_s" : "_per_cycle";
  std::vector<ClaimItem> items;
  for (int p : points_of(ctx)) {
    if (!convecting_regime(facts(ctx, p))) continue;
    Combined r = combined(ctx.rs, ctx.config, p, wc("onsets_rising" + unit));
    Combined f = combined(ctx.rs, ctx.config, p, wc("onsets_falling" + unit));
    if (!r.defined() || !f.defined()) continue;
    std::string note;
    V verdict;
    if (!r.has_interval() || !f.has_interval()) verdict = V::Inconclusive, note = "no interval";
    else if (r.half() > tolerance(res, r.value) || f.half() > tolerance(res, f.value))
      verdict = V::Inconclusive, note = "an interval is wider than " + res_text(res) + " of its value";
    else if (r.lo > f.hi) verdict = V::Reproduced;
    else if (r.hi < f.lo) verdict = V::NotReproduced, note = "more onsets while falling";
    else verdict = V::Inconclusive, note = "intervals overlap";
    items.push_back(item(ctx, p, "onsets rising - falling" + unit, difference(r, f), verdict,
                         note + (note.empty() ? "" : "; ") + "rising " + fmt_interval(r) + ", falling " + fmt_interval(f)));
  }
  ctx.items.insert(ctx.items.end(), items.begin(), items.end());
  return aggregate(items, "points (Γ > 1, μ_pw > 0)");
}

// ---- j_zero_frictionless_wall: at μ_pw = 0 both directions none and J intervals contain 0, within
// 20 % of the baseline J (the same point with μ_pw > 0, the largest μ_pw if several).
ClaimResult j_zero_frictionless_wall(ClaimContext& ctx) {
  const Resolution res = parse_resolution(ctx.row.resolution, 0.2, true);
  std::vector<ClaimItem> items;
  const auto pts = points_of(ctx);
  for (int p : pts) {
    const SceneFacts& f = facts(ctx, p);
    if (!(f.mu_pw == 0) || f.gamma <= 1) continue;
    const std::string dl = combined_direction(ctx.rs, ctx.config, p, Wall::Left);
    const std::string dr = combined_direction(ctx.rs, ctx.config, p, Wall::Right);
    if (dl == "n/a" && dr == "n/a") continue;
    Combined jl = combined(ctx.rs, ctx.config, p, wall_quantity(Wall::Left, "J_per_cycle"));
    Combined jr = combined(ctx.rs, ctx.config, p, wall_quantity(Wall::Right, "J_per_cycle"));
    // The baseline: the same scene with frictional walls.
    const std::string key = without_paths(ctx.rs.points[static_cast<std::size_t>(p)].spec, wall_friction_fields()).dump();
    int base = -1;
    for (int q : pts)
      if (facts(ctx, q).mu_pw > 0 &&
          without_paths(ctx.rs.points[static_cast<std::size_t>(q)].spec, wall_friction_fields()).dump() == key &&
          (base < 0 || facts(ctx, q).mu_pw > facts(ctx, base).mu_pw))
        base = q;
    double tol = kNaN;
    std::string note = "directions " + dl + "/" + dr;
    if (base >= 0) {
      Combined jb = mean_of({combined(ctx.rs, ctx.config, base, wall_quantity(Wall::Left, "J_per_cycle")),
                             combined(ctx.rs, ctx.config, base, wall_quantity(Wall::Right, "J_per_cycle"))});
      if (jb.defined()) tol = tolerance(res, jb.value);
      note += "; baseline " + ctx.rs.points[static_cast<std::size_t>(base)].name + " J = " + fmt(jb.value);
    }
    V verdict;
    auto contains0 = [](const Combined& j) { return j.has_interval() && j.lo <= 0 && j.hi >= 0; };
    if (dl == "down" || dl == "up" || dr == "down" || dr == "up") {
      verdict = V::NotReproduced;
      note += "; a convection cell at μ_pw = 0";
    } else if (!contains0(jl) || !contains0(jr)) {
      verdict = V::Inconclusive;
      note += "; a J interval is missing or excludes 0";
    } else if (!std::isfinite(tol)) {
      verdict = V::Inconclusive;
      note += "; no baseline run with μ_pw > 0 at this point to set the resolution";
    } else if (std::max(jl.half(), jr.half()) > tol) {
      verdict = V::Inconclusive;
      note += "; J half-width > " + res_text(res) + " of the baseline J (" + fmt(tol) + ")";
    } else {
      verdict = V::Reproduced;
    }
    items.push_back(item(ctx, p, "J_per_cycle (wall mean) at mu_pw = 0", mean_of({jl, jr}), verdict, note));
  }
  ctx.items.insert(ctx.items.end(), items.begin(), items.end());
  return aggregate(items, "points with μ_pw = 0");
}

}  // namespace shaker::report
