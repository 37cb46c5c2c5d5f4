#include "study/claims/claim_rules.h"

#include <cmath>

#include "results/format.h"

namespace shaker::report {

/// The paper's mechanism claims concern a shaken bed (Γ > 1: the bed takes off) against frictional
/// walls; points outside that regime (an amplitude sweep's Γ < 1 end, a μ_pw = 0 control) are not
/// evidence for or against them. Unknown facts (unparseable spec) keep the point.
bool convecting_regime(const SceneFacts& f) {
  return !(f.gamma <= 1) && !(f.mu_pw <= 0);
}

double tolerance(const Resolution& r, double reference) { return r.relative ? r.value * std::abs(reference) : r.value; }

std::string res_text(const Resolution& r) {
  return r.relative ? fmt(100 * r.value) + " %" : fmt(r.value);
}

ClaimItem item(const ClaimContext& ctx, int point, const std::string& what, const Combined& v, V verdict, std::string note) {
  ClaimItem i;
  i.point = point >= 0 ? ctx.rs.points[static_cast<std::size_t>(point)].name : "";
  i.item = what;
  i.value = v;
  i.verdict = verdict;
  i.note = std::move(note);
  return i;
}

/// Value within the band [c - h, c + h] with an interval no wider than `res` (absolute).
V band_rule(const Combined& v, double c, double h, double res, std::string& note) {
  if (!v.has_interval()) return note = "no interval", V::Inconclusive;
  if (v.half() > res) return note = "interval half-width " + fmt(v.half()) + " > resolution " + fmt(res), V::Inconclusive;
  if (v.lo >= c - h && v.hi <= c + h) return V::Reproduced;
  if (v.hi < c - h || v.lo > c + h) return note = "interval outside " + fmt(c) + " ± " + fmt(h), V::NotReproduced;
  return note = "interval straddles the edge of " + fmt(c) + " ± " + fmt(h), V::Inconclusive;
}

/// |a - b| within `tol`, from the difference's interval.
V equal_within(const Combined& d, double tol, std::string& note) {
  if (!d.has_interval()) return note = "no interval", V::Inconclusive;
  if (std::abs(d.value) + d.half() <= tol) return V::Reproduced;
  if (std::abs(d.value) - d.half() > tol) return note = "difference beyond ±" + fmt(tol), V::NotReproduced;
  return note = "difference interval straddles ±" + fmt(tol), V::Inconclusive;
}

std::vector<int> points_of(const ClaimContext& ctx) {
  std::vector<int> p;
  for (int i = 0; i < static_cast<int>(ctx.rs.points.size()); ++i)
    if (ctx.rs.has(ctx.config, i)) p.push_back(i);
  return p;
}

const SceneFacts& facts(const ClaimContext& ctx, int p) { return ctx.rs.points[static_cast<std::size_t>(p)].facts; }

Quantity ws(const std::string& key) {
  return {key, key, "", "/observables/wall_shear/" + key, "/observables/wall_shear/ci95/" + key, "wall_shear"};
}
Quantity wc(const std::string& key) {
  return {key, key, "", "/observables/wall_contacts/" + key, "/observables/wall_contacts/ci95/" + key, "wall_contacts"};
}

}  // namespace shaker::report
