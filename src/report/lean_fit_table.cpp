#include "report/lean_fit_table.h"

#include <cmath>
#include <map>

#include "results/format.h"
#include "results/point_values.h"

namespace shaker::report {
namespace {

std::string fmt_fitted(const FittedNumber& n, const char* unit) {
  if (!std::isfinite(n.value) && !std::isfinite(n.lo)) return "none in the fit";
  // No crossing in the fit itself, but in some resamples: how early the earliest 2.5 % put it.
  if (!std::isfinite(n.value)) return "none (97.5 % of resamples: not before " + fmt(n.lo) + unit + ")";
  auto end = [&](double x) { return std::isinf(x) ? std::string("beyond the data") : fmt(x); };
  const std::string value = std::isfinite(n.value) ? fmt(n.value) + unit : std::string("none");
  return value + " [" + end(n.lo) + ", " + end(n.hi) + "]";
}

}  // namespace

namespace {

// One point per run: each seed with its own interval (seeds combined first would widen the interval
// of a two-seed point by t(0.975, 1) = 12.7); the fit's error scale takes up any scatter between
// the seeds beyond their intervals.
void add_runs(const Series& s, const ResultSet& rs, std::vector<DecayFitPoint>& points) {
  for (const SeriesPoint& p : s.points) {
    if (!(p.x >= 0)) continue;
    for (int i : rs.runs_at(s.config, p.point)) {
      const nlohmann::json& r = rs.runs[static_cast<std::size_t>(i)].result;
      const Combined seed = mean_of({combine_seeds({sample_of(r, wall_quantity(Wall::Left, "band_dy_rel_over_d_per_cycle"))}),
                                     combine_seeds({sample_of(r, wall_quantity(Wall::Right, "band_dy_rel_over_d_per_cycle"))})});
      points.push_back(decay_fit_point(p.x, seed));
    }
  }
}

}  // namespace

std::vector<LeanFit> lean_fits(const std::vector<Series>& band, const ResultSet& rs) {
  std::vector<LeanFit> out;
  std::map<int, std::vector<DecayFitPoint>> all;  // per configuration, the runs of all its series
  std::map<int, int> series_of;
  for (const Series& s : band) {
    std::vector<DecayFitPoint> points;
    add_runs(s, rs, points);
    all[s.config].insert(all[s.config].end(), points.begin(), points.end());
    ++series_of[s.config];
    LeanFit f{s.config, s.label, rs.configs[static_cast<std::size_t>(s.config)].label, fit_decay(points)};
    if (!f.fit.ok) continue;
    // Without a flow at vertical walls there is nothing to stop: the crossings would be noise.
    f.flows = f.fit.y0.lo * f.fit.y0.hi > 0;
    out.push_back(f);
  }
  // A configuration measured in several series (another run length, the stopping rule): one fit
  // of all its runs as well; the findings quote it.
  for (const auto& [c, points] : all) {
    if (series_of[c] < 2) continue;
    const std::string& label = rs.configs[static_cast<std::size_t>(c)].label;
    LeanFit f{c, label + " [all runs]", label, fit_decay(points), false, true};
    if (!f.fit.ok) continue;
    f.flows = f.fit.y0.lo * f.fit.y0.hi > 0;
    out.push_back(f);
  }
  return out;
}

std::string lean_fit_finding(const std::vector<LeanFit>& fits, double largest_lean) {
  std::map<int, const LeanFit*> best;  // per configuration: the fit of all its runs, else its one series
  for (const LeanFit& f : fits) {
    if (!f.flows || !std::isfinite(f.fit.level_crossing.value)) continue;
    auto it = best.find(f.config);
    if (it == best.end() || f.all_runs) best[f.config] = &f;
  }
  if (best.empty()) return "";
  std::string s = "Side walls leaning outward stop the rolls rather than reverse them: the fitted wall-band flow falls to a "
                  "tenth of its vertical-wall value at ";
  std::size_t i = 0;
  bool reverses = false;
  for (const auto& [c, f] : best) {
    s += (i ? (i + 1 == best.size() ? " and " : ", ") : "") + fmt_fitted(f->fit.level_crossing, "°") + " (" + f->config_label + ")";
    reverses = reverses || std::isfinite(f->fit.zero_crossing.value);
    ++i;
  }
  return s + (reverses ? "; a fit changes sign (see the inclined-walls table)." :
              "; none changes sign up to the largest lean measured, " + fmt(largest_lean) + "°.");
}

Table lean_fit_table(const std::vector<LeanFit>& fits, std::vector<OutputFile>& files) {
  Table t;
  t.caption =
      "The stop from a fit: per series the outward leans (θ ≥ 0) fitted by y(θ) = c + (y0 − c) exp(−θ/τ), "
      "one point per run (the wall-mean band displacement of each seed), "
      "weighted least squares with each run's 95 % interval as its error (scaled up by √(χ²/dof) when the "
      "scatter exceeds them); intervals: 95 % percentiles of a parametric bootstrap (2 000 resamples, fixed "
      "seed). \"Stops at\" is the lean where the fitted flow falls to a tenth of its fitted vertical-wall value "
      "y0; \"reverses at\" the lean where it changes sign, which needs a level c of the other sign. "
      "\"beyond the data\": more than 2.5 % of the resamples never reach the level.";
  t.header = {"series", "runs fitted", "y0 [d/cycle]", "decay length τ", "level c at large leans [d/cycle]",
              "stops (a tenth) at", "reverses at", "χ²/dof"};
  Csv csv({"series", "points", "tilt_min_deg", "tilt_max_deg", "y0", "y0_lo", "y0_hi", "tau_deg", "tau_lo", "tau_hi",
           "level", "level_lo", "level_hi", "stop_deg", "stop_lo", "stop_hi", "reversal_deg", "reversal_lo",
           "reversal_hi", "chi2_per_dof", "error_scale", "flows_at_zero"});
  for (const LeanFit& lf : fits) {
    const DecayFit& f = lf.fit;
    const bool flows = lf.flows;
    const std::string none = "no flow at θ = 0 (y0's interval holds 0)";
    t.rows.push_back({lf.label, std::to_string(f.points) + " (" + fmt(f.x_min) + "–" + fmt(f.x_max) + "°)",
                      fmt_fitted(f.y0, ""), fmt_fitted(f.tau, "°"), fmt_fitted(f.asymptote, ""),
                      flows ? fmt_fitted(f.level_crossing, "°") : none,
                      flows ? fmt_fitted(f.zero_crossing, "°") : none, fmt(f.chi2_per_dof)});
    auto nums = [](const FittedNumber& n) {
      auto cell = [](double x) { return std::isinf(x) ? std::string(x > 0 ? "inf" : "-inf") : csv_num(x); };
      return std::vector<std::string>{cell(n.value), cell(n.lo), cell(n.hi)};
    };
    std::vector<std::string> row = {lf.label, std::to_string(f.points), csv_num(f.x_min), csv_num(f.x_max)};
    for (const FittedNumber* n : {&f.y0, &f.tau, &f.asymptote, &f.level_crossing, &f.zero_crossing})
      for (auto& cell : nums(*n)) row.push_back(cell);
    row.push_back(csv_num(f.chi2_per_dof));
    row.push_back(csv_num(f.error_scale));
    row.push_back(flows ? "yes" : "no");
    csv.row(row);
  }
  if (!t.rows.empty()) files.push_back({"inclined_fit.csv", csv.str()});
  return t;
}

}  // namespace shaker::report
