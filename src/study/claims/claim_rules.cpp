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

bool table1_scene(const SceneFacts& f) {
  auto near = [](double v, double t, double tol) { return std::abs(v - t) <= tol; };
  return near(f.W_over_d, 50, 0.5) && near(f.H_nominal_over_d, 20, 0.5) && near(f.frequency_hz, 20, 1e-6) &&
         near(f.a_over_d, 1, 1e-6) && f.mu_pw == 1 && f.mu_pp == 1 && f.tilt_left_deg == 0 && f.tilt_right_deg == 0 &&
         f.default_contact_choices;
}

V band_rule(const Combined& v, double c, double h, std::string& note) {
  if (!v.has_interval()) return note = "no interval", V::Inconclusive;
  if (v.lo >= c - h && v.hi <= c + h) return V::Reproduced;
  if (v.hi < c - h || v.lo > c + h) return note = "interval outside " + fmt(c) + " ± " + fmt(h), V::NotReproduced;
  return note = "interval straddles the edge of " + fmt(c) + " ± " + fmt(h), V::Inconclusive;
}

V side_rule(const Combined& v, double boundary, int sign, std::string& note) {
  if (!v.has_interval()) return note = "no interval", V::Inconclusive;
  const double lo = sign > 0 ? v.lo : -v.hi, hi = sign > 0 ? v.hi : -v.lo, b = sign * boundary;
  if (lo > b) return V::Reproduced;
  if (hi < b) return note = "interval wholly on the other side of " + fmt(boundary), V::NotReproduced;
  return note = "interval contains " + fmt(boundary), V::Inconclusive;
}

Combined weighted_slope(const std::vector<double>& x, const std::vector<Combined>& y, std::string& note) {
  std::vector<double> xs, ys, ws;
  Combined out;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!std::isfinite(x[i]) || !y[i].has_interval() || !(y[i].half() > 0)) continue;
    const double se = y[i].half() / 1.96;
    xs.push_back(x[i]), ys.push_back(y[i].value), ws.push_back(1 / (se * se));
    out.seeds += y[i].seeds, out.cycles += y[i].cycles;
  }
  note = std::to_string(xs.size()) + " points";
  if (xs.size() < 2) return note += ", too few with an interval", out;
  double sw = 0, sx = 0, sy = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) sw += ws[i], sx += ws[i] * xs[i], sy += ws[i] * ys[i];
  const double mx = sx / sw, my = sy / sw;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) sxx += ws[i] * (xs[i] - mx) * (xs[i] - mx), sxy += ws[i] * (xs[i] - mx) * (ys[i] - my);
  if (!(sxx > 0)) return note += ", no spread in x", out;
  out.value = sxy / sxx;
  double chi2 = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double r = ys[i] - my - out.value * (xs[i] - mx);
    chi2 += ws[i] * r * r;
  }
  // Points that scatter about the line more than their errors say (chi2/dof > 1) carry a variance
  // the errors miss: the slope's error is scaled by the Birge ratio sqrt(chi2/dof), and the scale,
  // itself estimated from the n - 2 residuals, takes t with n - 2 dof.
  const int dof = static_cast<int>(xs.size()) - 2;
  const double birge = dof > 0 ? chi2 / dof : kNaN;
  double half = 1.96 / std::sqrt(sxx);
  if (dof > 0 && birge > 1) half = std::max(half, t975(dof) * std::sqrt(birge) / std::sqrt(sxx));
  out.lo = out.value - half, out.hi = out.value + half;
  note += ", weighted slope; χ²/dof = " + (dof > 0 ? fmt(birge) : std::string("n/a")) +
          (dof > 0 && birge > 1 ? " (error scaled by its square root, t with " + std::to_string(dof) + " dof)" : "");
  return out;
}

ClaimResult judge_named(ClaimContext& ctx, std::vector<ClaimItem> items, const std::vector<bool>& named,
                        const std::string& what) {
  std::vector<ClaimItem> deciding;
  for (std::size_t i = 0; i < items.size(); ++i) {
    items[i].extension = i < named.size() && !named[i];
    if (items[i].extension) items[i].note = "extension" + std::string(items[i].note.empty() ? "" : "; ") + items[i].note;
    else deciding.push_back(items[i]);
  }
  ctx.items.insert(ctx.items.end(), items.begin(), items.end());
  return aggregate(deciding, what);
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

Quantity ws(const std::string& key) { return block_quantity("wall_shear", key); }
Quantity wc(const std::string& key) { return block_quantity("wall_contacts", key); }

}  // namespace shaker::report
