#include "report/work_precision_section.h"

#include <algorithm>
#include <cmath>

#include "results/format.h"
#include "util/table.h"
#include "study/work_precision/compare.h"
#include "report/work_precision_plot.h"

namespace shaker::report {

namespace {

const char* kCsv = "work_precision_bed.csv";

std::vector<std::string> setting_cells(const std::string& against, const WpRun& w) {
  return {against, w.backend, w.knob, w.value, w.rec->seed, fmt(w.dt_s), fmt(w.steps_per_cycle), fmt(w.s_per_cycle), w.time_source};
}

std::string shown(double e, const BedObsInfo& o) { return fmt(e * o.shown_scale) + " " + o.shown_unit; }

/// "floor force profile 1.2 % of Mg; ... (k of 9 at or below the noise floor)" for one row.
std::string facts(const WpComparison& c, std::size_t r) {
  const auto& obs = bed_observables();
  std::string t;
  int low = 0, defined = 0;
  for (std::size_t k = 0; k < obs.size(); ++k) {
    const BedError& e = c.errors[r][k];
    t += (k ? "; " : "") + obs[k].label + " ";
    if (!e.defined()) {
      t += "n/a";
      continue;
    }
    ++defined;
    t += shown(e.value, obs[k]);
    if (within_noise(e.value, c.noise[k])) {
      ++low;
      t += " (≤ noise floor " + fmt(c.noise[k] * obs[k].shown_scale) + ")";
    }
  }
  const bool noise_known = std::any_of(c.noise.begin(), c.noise.end(), [](double x) { return std::isfinite(x); });
  return t + (noise_known ? " — " + std::to_string(low) + " of " + std::to_string(defined) + " defined errors at or below the noise floor"
                          : " — noise floor unknown");
}

int row_of(const WpComparison& c, int run) {
  for (std::size_t r = 0; r < c.rows.size(); ++r)
    if (c.rows[r] == run) return static_cast<int>(r);
  return -1;
}

/// The default setting's run on a backend's ladder at the reference seed, or -1.
int default_run(const WpSet& s, const WpBackend& b, bool reference) {
  for (int i : b.ladder) {
    const WpRun& w = s.runs[static_cast<std::size_t>(i)];
    const bool hit = reference ? std::abs(w.fraction - kNativeDefaultFraction) < 1e-9 : std::abs(w.steps_per_cycle - kBox2dDefaultStepsPerCycle) < 0.5;
    if (hit && b.is_ref_seed(s.runs, i)) return i;
  }
  return -1;
}

std::string default_note(const WpSet& s, const std::vector<WpComparison>& cs) {
  std::string t = "**Default settings.** ";
  const int nd = default_run(s, s.reference, true), bd = default_run(s, s.rigid, false);
  auto about = [&](int run, const WpComparison& c) -> std::string {
    if (!c.missing.empty()) return c.label + ": not computed (" + c.missing + ").";
    if (run == c.reference) return c.label + ": it is the reference.";
    const int r = row_of(c, run);
    return r < 0 ? c.label + ": not compared." : "Against " + c.reference_label + ": " + facts(c, static_cast<std::size_t>(r)) + ".";
  };
  auto cost = [&](int run) {
    const WpRun& w = s.runs[static_cast<std::size_t>(run)];
    return fmt(w.s_per_cycle) + " s per simulated cycle, " + w.time_source;
  };
  if (nd < 0) t += "No native run at the default dt = t_c/10. ";
  else t += "Native default (dt = t_c/10, " + cost(nd) + "). " + about(nd, cs[0]) + " ";
  if (bd < 0) t += "No Box2D run at the default 2000 steps per cycle, 8/3 iterations.";
  else t += "Box2D default (2000 steps per cycle, 8/3 iterations, " + cost(bd) + "). " + about(bd, cs[1]) + " " + about(bd, cs[2]);
  if (nd >= 0 && bd >= 0) {
    const double a = s.runs[static_cast<std::size_t>(nd)].s_per_cycle, b = s.runs[static_cast<std::size_t>(bd)].s_per_cycle;
    if (a > 0 && b > 0) t += " Per simulated cycle the Box2D default takes " + fmt(b / a) + "× the native default's wall time.";
  }
  return t;
}

}  // namespace

WorkPrecisionSection work_precision_section(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files) {
  WorkPrecisionSection sec;
  Figure& fig = sec.figure;
  fig.id = "work_precision";
  fig.title = "Work-precision (bed level)";
  fig.csv_files = {kCsv};
  const auto& obs = bed_observables();
  Csv csv({"comparison", "reference", "backend", "run", "seed", "role", "knob", "value", "dt_s", "steps_per_cycle",
           "s_per_cycle", "time_source", "observable", "unit", "error", "noise_floor", "within_noise", "note"});
  if (rs.work_precision.empty()) {
    files.push_back({kCsv, csv.str()});
    fig.empty_reason = "No work-precision runs (finished runs under a directory named `work_precision`; "
                       "`shaker run experiments/suite.json --only work_precision`, docs/work_precision.md).";
    return sec;
  }
  const WpSet set = work_precision_runs(rs);
  const std::vector<WpComparison> cs = wp_comparisons(set);

  sec.notes.push_back(
      std::to_string(set.runs.size()) + " work-precision run(s). Each setting's error per bed observable against a "
      "reference run (definitions: docs/work_precision.md, \"Bed-level work-precision\"): native against the native finest "
      "dt; Box2D against its own finest steps per cycle (self-convergence) and against the native finest (model gap). "
      "The noise floor is the same error between a second seed and the reference at the finest setting (model gap: "
      "√((native² + Box2D²)/2)); an error at or below it reads `≤ noise (x)`, x the noise floor, and is drawn hollow at x. "
      "Work: wall seconds per simulated cycle, from `bench_times.json` (`shaker bench`, fastest of 3 repeats) or, "
      "flagged, the run's own wall time per step × steps per cycle (settling and observers included, machine loaded).");
  for (const auto& c : cs) {
    if (!c.missing.empty()) sec.notes.push_back("**" + c.label + "**: not computed — " + c.missing + ".");
    else if (std::none_of(c.noise.begin(), c.noise.end(), [](double x) { return std::isfinite(x); }))
      sec.notes.push_back("**" + c.label + "**: noise floor " + c.noise_source + "; no error is marked ≤ noise.");
  }
  for (const auto& n : set.notes) sec.notes.push_back(n);

  Table t;
  t.caption = "Every setting: the error per observable against the reference of its comparison (the reference row "
              "names it; the noise-floor row gives the noise floor of each observable).";
  t.header = {"error against", "backend", "knob", "value", "seed", "dt [s]", "steps/cycle", "s/cycle", "time source"};
  for (const auto& o : obs) t.header.push_back(o.label + " [" + o.shown_unit + "]");
  auto csv_rows = [&](const WpComparison& c, const WpRun& w, const std::string& role, const BedErrors* e, const NoiseFloor* n) {
    for (std::size_t k = 0; k < obs.size(); ++k) {
      const double err = e ? (*e)[k].value : n ? (*n)[k] : kNaN;
      const double nf = c.noise[k];
      csv.row({c.id, c.reference_label, w.backend, w.rec->dir().string(), w.rec->seed, role, w.knob, w.value, csv_num(w.dt_s),
               csv_num(w.steps_per_cycle), csv_num(w.s_per_cycle), w.time_source, obs[k].key, obs[k].unit, csv_num(err),
               csv_num(nf), std::isfinite(err) && std::isfinite(nf) ? (within_noise(err, nf) ? "yes" : "no") : "",
               e && !(*e)[k].defined() ? (*e)[k].why : role == "noise floor" ? c.noise_source : ""});
    }
  };
  for (const auto& c : cs) {
    if (!c.missing.empty()) {
      t.rows.push_back({c.label, c.backend, "not computed: " + c.missing});
      continue;
    }
    const WpRun& ref = set.runs[static_cast<std::size_t>(c.reference)];
    auto row = setting_cells(c.label, ref);
    row[2] = "reference: " + row[2];
    for (std::size_t k = 0; k < obs.size(); ++k) row.push_back("reference");
    t.rows.push_back(row);
    csv_rows(c, ref, "reference", nullptr, nullptr);
    std::vector<std::string> nrow = {c.label, c.backend, "noise floor", c.noise_source, "", "", "", "", ""};
    for (std::size_t k = 0; k < obs.size(); ++k) nrow.push_back(std::isfinite(c.noise[k]) ? fmt(c.noise[k] * obs[k].shown_scale) : "unknown");
    t.rows.push_back(nrow);
    const WpBackend& b = c.rigid ? set.rigid : set.reference;
    if (!c.model_gap && b.replicate >= 0) csv_rows(c, set.runs[static_cast<std::size_t>(b.replicate)], "noise floor", nullptr, &c.noise);
    for (std::size_t r = 0; r < c.rows.size(); ++r) {
      const WpRun& w = set.runs[static_cast<std::size_t>(c.rows[r])];
      auto cells = setting_cells(c.label, w);
      for (std::size_t k = 0; k < obs.size(); ++k) {
        const BedError& e = c.errors[r][k];
        cells.push_back(error_cell(e.value, c.noise[k], obs[k]));
      }
      t.rows.push_back(cells);
      csv_rows(c, w, w.ladder ? "ladder" : "knob", &c.errors[r], nullptr);
    }
  }
  for (const auto& w : set.runs) {
    const bool compared = w.same_scene && w.role != WpRole::Listed;
    if (compared) continue;
    const std::string why = !w.same_scene ? "another bed (" + w.scene_diff + ")" : "backend without a comparison";
    auto cells = setting_cells("not compared: " + why, w);
    t.rows.push_back(cells);
    sec.notes.push_back("`" + w.rec->dir().string() + "` is not compared: " + why + ".");
  }
  files.push_back({kCsv, csv.str()});
  fig.tables.push_back(t);

  Table eps;
  eps.caption = "Time to reach error ε: the cheapest setting (fewest steps per cycle) on the steps ladder, at the "
                "reference's seed, whose error ≤ ε, with its wall time per simulated cycle; \"below noise floor "
                "resolution\" when ε is below the noise floor. The ε are fixed in docs/work_precision.md.";
  eps.header = {"comparison", "observable", "noise floor", "ε₁", "cheapest setting with error ≤ ε₁", "ε₂",
                "cheapest setting with error ≤ ε₂"};
  for (const auto& c : cs) {
    if (!c.missing.empty()) continue;
    for (std::size_t k = 0; k < obs.size(); ++k) {
      const auto& o = obs[k];
      eps.rows.push_back({c.label, o.label, std::isfinite(c.noise[k]) ? shown(c.noise[k], o) : "unknown", shown(o.eps[0], o),
                          time_to_eps(set, c, k, o.eps[0]), shown(o.eps[1], o), time_to_eps(set, c, k, o.eps[1])});
    }
  }
  fig.tables.push_back(eps);
  sec.defaults_note = default_note(set, cs);

  fig.panels = work_precision_panels(set, cs, gp);
  fig.caption = "Log-log: error against wall seconds per simulated cycle, one panel per observable. Lines: the steps "
                "ladders (native dt; Box2D steps per cycle, against Box2D's finest and against the native finest); "
                "labelled diamonds: the other knobs (iterations, restitution threshold, length unit) and second seeds; "
                "hollow markers: errors at or below the noise floor, drawn at it; dashed: the noise floors.";
  return sec;
}

}  // namespace shaker::report
