#include "report/report_content.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "report/answer_table.h"
#include "report/fig_answer.h"
#include "report/findings.h"
#include "report/point_title.h"
#include "report/contact_model_table.h"
#include "report/direction_map.h"
#include "report/fig_displacement.h"
#include "report/fig_phase.h"
#include "report/fig_sweeps.h"
#include "results/format.h"
#include "results/point_values.h"

namespace shaker::report {

namespace {

/// Measured cycles of a record: the largest "cycles" of its observable blocks.
/// A path as the user would type it: relative to the working directory when it lies below it, so
/// that the report names no directory of the machine it was made on.
std::string shown_path(const std::filesystem::path& p) {
  std::error_code ec;
  const std::filesystem::path rel = std::filesystem::relative(p, std::filesystem::current_path(), ec);
  return !ec && !rel.empty() && rel.begin()->string() != ".." ? rel.string() : p.string();
}

double run_cycles(const nlohmann::json& r) {
  double c = kNaN;
  if (r.contains("observables") && r["observables"].is_object())
    for (const auto& [name, b] : r["observables"].items())
      if (b.is_object() && b.contains("cycles") && b["cycles"].is_number())
        c = std::isfinite(c) ? std::max(c, b["cycles"].get<double>()) : b["cycles"].get<double>();
  return c;
}

}  // namespace

ReportContent build_content(const ResultSet& rs, const ClaimVerdicts& claims, const Gnuplot& gp,
                            std::vector<OutputFile>& files) {
  ReportContent rc;
  std::string inputs;
  for (const auto& i : rs.inputs) inputs += (inputs.empty() ? "`" : ", `") + shown_path(i) + "`";
  rc.summary.push_back(std::to_string(rs.runs.size()) + " finished run(s) from " + std::to_string(rs.files_found) +
                       " result.json file(s) under " + inputs + " (" + std::to_string(rs.skipped.size()) + " skipped), in " +
                       std::to_string(rs.configs.size()) + " configuration(s) at " + std::to_string(rs.points.size()) +
                       " scene point(s)." +
                       (rs.work_precision.empty() ? std::string()
                                                  : " " + std::to_string(rs.work_precision.size()) +
                                                        " work-precision run(s) (under a `work_precision` directory) "
                                                        "feed only the work-precision section."));
  rc.summary.push_back(
      rs.reference >= 0
          ? "Differences are taken from the paper's model, **" + rs.configs[0].label + "**, at the same scene point."
          : "There are no native/paper_linear runs: the tables show values without differences from the paper's model.");
  rc.summary.push_back("Seeds of one configuration at one scene point are replicates (docs/report.md, \"Seeds\"): two seeds "
                       "are pooled into one interval unless a test finds an offset between them (then t₀.₉₇₅,₁ = 12.7 on "
                       "their spread); three or more give a random-effects interval. Cells read `value [lo, hi]`; "
                       "✱ marks a difference whose interval excludes 0; n/a = undefined.");
  std::vector<std::string> warn;
  for (const auto& r : rs.runs)
    if (r.status != "ok") warn.push_back("`" + shown_path(r.dir()) + "` (" + r.status + ")");
  if (!warn.empty()) {
    std::string w = "Included with a warning status: ";
    for (std::size_t i = 0; i < warn.size(); ++i) w += (i ? ", " : "") + warn[i];
    rc.summary.push_back(w + ".");
  }
  rc.plots_drawn = gp.available();
  rc.plots_note = gp.available() ? "Plots drawn by " + gp.version() + "."
                                 : "Plots were skipped: " + gp.why_not() + ". The tables and CSV files are complete.";

  rc.inputs.header = {"run", "configuration", "point", "seed", "status", "cycles", "particles"};
  for (const auto& r : rs.runs)
    rc.inputs.rows.push_back({shown_path(r.dir()), rs.configs[static_cast<std::size_t>(r.config)].label,
                              rs.points[static_cast<std::size_t>(r.point)].name, r.seed, r.status, fmt(run_cycles(r.result)),
                              r.result.contains("particles") ? r.result["particles"].dump() : "n/a"});
  // Work-precision runs are settings of one bed, not configurations or points (docs/report.md §1).
  for (const auto& r : rs.work_precision)
    rc.inputs.rows.push_back({shown_path(r.dir()), "work-precision (" + r.backend + ")", "—", r.seed, r.status,
                              fmt(run_cycles(r.result)), r.result.contains("particles") ? r.result["particles"].dump() : "n/a"});
  if (!rs.work_precision.empty())
    rc.inputs.caption = "Runs under a `work_precision` directory (configuration \"work-precision\", point —) are not "
                        "configurations or scene points: they feed only the work-precision section, not the tables, "
                        "figures or claims.";
  rc.skipped.header = {"result.json", "reason"};
  for (const auto& s : rs.skipped) rc.skipped.rows.push_back({shown_path(s.file), s.reason});

  rc.configurations.header = {"configuration", "backend", "contact model", "role", "scene points", "runs"};
  for (int c = 0; c < static_cast<int>(rs.configs.size()); ++c) {
    int pts = 0, runs = 0;
    for (int p = 0; p < static_cast<int>(rs.points.size()); ++p) {
      pts += rs.has(c, p) ? 1 : 0;
      runs += static_cast<int>(rs.runs_at(c, p).size());
    }
    const auto& cf = rs.configs[static_cast<std::size_t>(c)];
    rc.configurations.rows.push_back({cf.label, cf.backend, cf.contact_model, cf.reference ? "paper model (reference)" : "",
                                      std::to_string(pts), std::to_string(runs)});
  }
  rc.points.header = {"point", "scene", "W/d", "H/d (nominal)", "α = H/W", "a/d", "f [Hz]", "Γ", "a ω [m/s]", "μ_pw", "μ_pp", "e (pp)",
                      "distinguishing spec fields", "configurations", "runs"};
  for (int p = 0; p < static_cast<int>(rs.points.size()); ++p) {
    const auto& pt = rs.points[static_cast<std::size_t>(p)];
    const auto& f = pt.facts;
    int cs = 0, runs = 0;
    for (int c = 0; c < static_cast<int>(rs.configs.size()); ++c) {
      cs += rs.has(c, p) ? 1 : 0;
      runs += static_cast<int>(rs.runs_at(c, p).size());
    }
    rc.points.rows.push_back({pt.name, point_title(pt).substr(0, point_title(pt).rfind(" · ")), fmt(f.W_over_d), fmt(f.H_nominal_over_d), fmt(f.alpha()), fmt(f.a_over_d),
                              fmt(f.frequency_hz), fmt(f.gamma), fmt(f.a_omega_m_s), fmt(f.mu_pw), fmt(f.mu_pp),
                              fmt(f.restitution),
                              (pt.differing.empty() ? std::string("—") : pt.differing) +
                                  (f.parsed ? "" : " (spec not parseable: " + f.parse_error + ")"),
                              std::to_string(cs), std::to_string(runs)});
  }

  AnswerTable answer = answer_table(rs);
  rc.answer = answer.table;
  rc.answer_note = answer.note;
  files.push_back({"answer.csv", answer.csv});

  ContactModelTables cm = contact_model_tables(rs);
  rc.contact_model = cm.per_point;
  files.push_back({"contact_models.csv", cm.csv});
  rc.contact_model_note =
      "Per scene point and configuration: the value with its 95 % interval and the seeds and cycles behind it; for every "
      "configuration other than the paper's model, Δ = value − reference ± √(h² + h_ref²), ✱ when that interval excludes 0. "
      "Directions: the wall-band direction at each wall (docs/observables.md §4), combined over seeds from the combined "
      "wall-band interval, with the per-seed tally.";
  if (rs.runs.empty()) rc.contact_model_note = "No finished runs.";

  rc.claims_defined = claims.file.found && !claims.file.rows.empty();
  if (!claims.file.found) rc.claims_note = "claims not defined";
  else if (claims.file.rows.empty())
    rc.claims_note = "claims not defined (" + shown_path(claims.file.path) + ": " +
                     (claims.file.error.empty() ? "the claims table is empty" : claims.file.error) + ")";
  else {
    const std::string shown = shown_path(claims.file.path);
    rc.claims_note = "Claims and rules read from `" + shown +
                     "`; one verdict per configuration, judged at each claim's named scene (docs/claims.md); runs at "
                     "other points are extensions with their own verdicts (details in claims.csv, column scope).";
    rc.claims = claims_table(rs, claims);
    files.push_back({"claims.csv", claims_csv(claims)});
  }

  rc.figures.push_back(answer_figure(rs, gp, files));
  rc.figures.push_back(displacement_figure(rs, gp, files));
  rc.figures.push_back(width_depth_figure(rs, gp, files));
  rc.figures.push_back(amplitude_figure(rs, gp, files));
  rc.figures.push_back(inclined_walls_figure(rs, gp, files));
  rc.figures.push_back(direction_map_figure(rs, gp, files));
  rc.figures.push_back(phase_figure(rs, gp, files));
  rc.work_precision = work_precision_section(rs, gp, files);
  rc.stability = stability_section(rs, files);
  rc.findings = findings(rs, claims, rc.figures);
  rc.verdicts = verdict_matrix(rs, claims);
  rc.lede = std::to_string(rs.runs.size()) + " runs of " + std::to_string(rs.configs.size()) + " configurations (backend / contact model) at " +
            std::to_string(rs.points.size()) + " scene points" +
            (rs.reference >= 0 ? "; the paper's model is " + rs.configs[static_cast<std::size_t>(rs.reference)].label : "") + ".";
  for (const auto& f : files) rc.data_files.push_back(f.name);
  return rc;
}

}  // namespace shaker::report
