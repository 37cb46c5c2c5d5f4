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

// ---- drag_down: at the Table 1 scene, net_tangential_N wholly < 0 -> reproduced, wholly > 0 -> not.
ClaimResult drag_down(ClaimContext& ctx) {
  std::vector<ClaimItem> items;
  std::vector<bool> named;
  for (int p : points_of(ctx)) {
    if (!convecting_regime(facts(ctx, p))) continue;
    Combined v = combined(ctx.rs, ctx.config, p, ws("net_tangential_N"));
    if (!v.defined()) continue;
    std::string note;
    const V verdict = side_rule(v, 0, -1, note);
    items.push_back(item(ctx, p, "net_tangential_N [N]", v, verdict, note));
    named.push_back(table1_scene(facts(ctx, p)));
  }
  return judge_named(ctx, items, named, "runs of the Table 1 scene");
}

// ---- impulse_asymmetry: at the Table 1 scene, down_up_ratio wholly > 1 -> reproduced, wholly < 1 -> not.
ClaimResult impulse_asymmetry(ClaimContext& ctx) {
  std::vector<ClaimItem> items;
  std::vector<bool> named;
  for (int p : points_of(ctx)) {
    if (!convecting_regime(facts(ctx, p))) continue;
    Combined ratio = combined(ctx.rs, ctx.config, p, ws("down_up_ratio"));
    if (!ratio.defined()) continue;
    std::string note;
    const V verdict = side_rule(ratio, 1, +1, note);
    items.push_back(item(ctx, p, "down_up_ratio", ratio, verdict, note));
    named.push_back(table1_scene(facts(ctx, p)));
  }
  return judge_named(ctx, items, named, "runs of the Table 1 scene");
}

namespace {

/// One of wall_contacts.rising_vs_falling's comparisons (v2 records).
Quantity rising_vs_falling(const std::string& definition) {
  const std::string base = "/observables/wall_contacts/rising_vs_falling/" + definition;
  return {"rising_minus_falling_" + definition, "rising − falling (" + definition + ")", "", base + "/rising_minus_falling",
          base + "/ci95", "wall_contacts"};
}

}  // namespace

// ---- onsets_rising: at the Table 1 scene, onsets per second of rising flight against falling
// flight, the impact apart: "rising" -> reproduced, "falling" -> not; the note says whether the
// four definitions agree.
ClaimResult onsets_rising(ClaimContext& ctx) {
  std::vector<ClaimItem> items;
  std::vector<bool> named;
  const char* defs[4] = {"per_s_impact_apart", "per_cycle_impact_apart", "per_s_impact_as_falling",
                         "per_cycle_impact_as_falling"};
  for (int p : points_of(ctx)) {
    if (!convecting_regime(facts(ctx, p))) continue;
    Combined v = combined(ctx.rs, ctx.config, p, rising_vs_falling(defs[0]));
    if (!v.defined()) continue;
    std::string note;
    const V verdict = side_rule(v, 0, +1, note);
    std::string others;
    bool agree = true;
    for (int k = 1; k < 4; ++k) {
      Combined o = combined(ctx.rs, ctx.config, p, rising_vs_falling(defs[k]));
      std::string n2;
      const V ov = side_rule(o, 0, +1, n2);
      agree = agree && ov == verdict;
      others += std::string(others.empty() ? "" : ", ") + defs[k] + " " + verdict_text(ov);
    }
    note += std::string(note.empty() ? "" : "; ") + (agree ? "all four definitions agree" : "definitions disagree: " + others);
    items.push_back(item(ctx, p, "onsets per s rising − falling (flight, impact apart)", v, verdict, note));
    named.push_back(table1_scene(facts(ctx, p)));
  }
  return judge_named(ctx, items, named, "runs of the Table 1 scene");
}

// ---- j_zero_frictionless_wall: at the Table 1 scene with μ_pw = 0, both walls' wall-band
// direction none -> reproduced; down or up at either wall -> not reproduced.
ClaimResult j_zero_frictionless_wall(ClaimContext& ctx) {
  std::vector<ClaimItem> items;
  std::vector<bool> named;
  for (int p : points_of(ctx)) {
    const SceneFacts& f = facts(ctx, p);
    if (!(f.mu_pw == 0) || f.gamma <= 1) continue;
    const std::string dl = combined_direction(ctx.rs, ctx.config, p, Wall::Left);
    const std::string dr = combined_direction(ctx.rs, ctx.config, p, Wall::Right);
    if (dl == "n/a" && dr == "n/a") continue;
    Combined band = mean_of({combined(ctx.rs, ctx.config, p, wall_quantity(Wall::Left, "band_dy_rel_over_d_per_cycle")),
                             combined(ctx.rs, ctx.config, p, wall_quantity(Wall::Right, "band_dy_rel_over_d_per_cycle"))});
    std::string note = "directions " + dl + "/" + dr;
    V verdict;
    if (dl == "down" || dl == "up" || dr == "down" || dr == "up") {
      verdict = V::NotReproduced;
      note += "; a wall flow at μ_pw = 0";
    } else if (dl == "none" && dr == "none") {
      verdict = V::Reproduced;
    } else {
      verdict = V::Inconclusive;
      note += "; a wall without a reading";
    }
    SceneFacts g = f;
    g.mu_pw = 1;
    items.push_back(item(ctx, p, "wall-band dy_rel/d per cycle (wall mean) at μ_pw = 0", band.defined() ? band : Combined{},
                         verdict, note));
    named.push_back(table1_scene(g));
  }
  return judge_named(ctx, items, named, "Table 1 runs with μ_pw = 0");
}

}  // namespace shaker::report
