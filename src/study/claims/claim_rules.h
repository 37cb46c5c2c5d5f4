#pragma once
// The building blocks the claim evaluators share (claim_evaluators.cpp, fig4_claims.cpp,
// cell_claims.cpp): the convecting regime, the band and equality rules, elementary test items, and
// the evaluators themselves, which claim_evaluators() lists by claim id.

#include <string>
#include <vector>

#include "results/point_values.h"
#include "study/claims/claim_evaluators.h"

namespace shaker::report {

using V = Verdict;

/// The paper's mechanism claims concern a shaken bed (Γ > 1: the bed takes off) against frictional
/// walls; points outside that regime (an amplitude sweep's Γ < 1 end, a μ_pw = 0 control) are not
/// evidence for or against them. Unknown facts (unparseable spec) keep the point.
bool convecting_regime(const SceneFacts& f);
/// A resolution as an absolute tolerance around `reference`.
double tolerance(const Resolution& r, double reference);
std::string res_text(const Resolution& r);
ClaimItem item(const ClaimContext& ctx, int point, const std::string& what, const Combined& v, V verdict,
               std::string note = "");
/// The Table 1 scene (docs/claims.md): W/d = 50, nominal H/d = 20, f = 20 Hz, a/d = 1,
/// μ_pw = μ_pp = 1, vertical side walls, the default contact choices (SceneFacts), whatever the
/// contact model.
bool table1_scene(const SceneFacts& f);
/// Interval wholly inside [c - h, c + h] -> reproduced, wholly outside -> not reproduced, else inconclusive.
V band_rule(const Combined& v, double c, double h, std::string& note);
/// Interval wholly on the claimed side of `boundary` (sign +1: above, -1: below) -> reproduced,
/// wholly on the other side -> not reproduced, containing it -> inconclusive.
V side_rule(const Combined& v, double boundary, int sign, std::string& note);
/// Weighted least-squares slope of y on x (weights 1/se^2 from the points' 95 % intervals) with its
/// 95 % interval from those uncertainties (normal quantile). Points without an interval are skipped.
Combined weighted_slope(const std::vector<double>& x, const std::vector<Combined>& y, std::string& note);
/// Pushes the items into ctx.items, marking those for which `named` is false as extensions, and
/// decides the claim from the named ones alone.
ClaimResult judge_named(ClaimContext& ctx, std::vector<ClaimItem> items, const std::vector<bool>& named,
                        const std::string& what);
/// |a - b| within `tol`, from the difference's interval.
V equal_within(const Combined& d, double tol, std::string& note);
/// The scene points the configuration has runs at.
std::vector<int> points_of(const ClaimContext& ctx);
const SceneFacts& facts(const ClaimContext& ctx, int p);
/// A wall_shear / wall_contacts observable by key, with its interval.
Quantity ws(const std::string& key);
Quantity wc(const std::string& key);

// The evaluators (docs/claims.md): the Fig. 4 mechanism claims (fig4_claims.cpp) ...
ClaimResult drag_down(ClaimContext& ctx);
ClaimResult impulse_asymmetry(ClaimContext& ctx);
ClaimResult onsets_rising(ClaimContext& ctx);
ClaimResult j_zero_frictionless_wall(ClaimContext& ctx);
// ... and the cell-geometry and trend claims (cell_claims.cpp).
ClaimResult j_falls_with_mu_pw(ClaimContext& ctx);
ClaimResult w_constant_small_alpha(ClaimContext& ctx);
ClaimResult w_linear_large_alpha(ClaimContext& ctx);
ClaimResult h_fraction(ClaimContext& ctx);
ClaimResult h_falls_with_amplitude(ClaimContext& ctx);
ClaimResult j_rises_with_amplitude(ClaimContext& ctx);
ClaimResult w_h_insensitive_to_mu(ClaimContext& ctx);
ClaimResult w_rises_with_restitution(ClaimContext& ctx);

}  // namespace shaker::report
