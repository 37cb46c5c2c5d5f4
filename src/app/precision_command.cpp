// `shaker precision`: the contact-level part of the work-precision study. For each backend, each
// closed-form contact case (contact_precision.h) at each dt of the ladder: the measured values, the
// closed form, the relative error and the wall time (min over --repeat runs, step() only); then per
// backend the cheapest setting at which the normal-pair restitution error is below 1e-2 and 1e-3.
// Writes DIR/contact_precision.csv atomically; prints Markdown (or JSON with --json).

#include "app/precision_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "backends/backend_table.h"
#include "app/cli.h"
#include "study/precision/contact_precision.h"
#include "study/precision/precision_outputs.h"
#include "util/atomic_write.h"
#include "run/run.h"
#include "util/build_info.h"
#include "util/host_info.h"
#include "util/spec_error.h"

namespace shaker {

namespace {

using nlohmann::json;

/// "measured (error)" for a Markdown cell; "" when the row has no such quantity.
std::string cell(const PrecisionRow& r, const char* name, const char* fmt = "%.5g") {
  const PrecisionQuantity* q = r.find(name);
  if (!q) return "";
  return precision_number(q->measured, fmt) + " (" + precision_number(q->rel_error, "%+.1e") + ")";
}

void print_markdown(const std::vector<PrecisionRow>& rows, const std::vector<TimeToError>& tte,
                    const json& closed, const json& settings, const std::filesystem::path& csv, int repeat,
                    int phases) {
  const json& p = closed["pair"];
  const json& w = closed["wall"];
  const json& o = closed["oblique_sliding"];
  std::printf("## Contact-level work-precision\n\n");
  std::printf("Closed forms (linear spring-dashpot, unclamped, v = %.4g m/s): pair e = %.6f, t_c = %.6g s; "
              "wall e = %.6f, t_c = %.6g s, e_c = %.6f.\n",
              closed["impact_speed_m_s"].get<double>(), p["e"].get<double>(), p["t_c_s"].get<double>(),
              w["e"].get<double>(), w["t_c_s"].get<double>(), w["e_compressive"].get<double>());
  std::printf("oblique_sliding: 45 deg, mu_pw = %.3g (sliding check 3.5 mu (1+e*) v_n / u_t0 = %.3f native, "
              "%.3f Box2D, < 1: slides throughout).\n",
              o["mu_pw"].get<double>(), o["sliding_ratio_native"].get<double>(),
              o["sliding_ratio_box2d"].get<double>());
  std::printf("Cells: measured mean over %d contact-onset phases (signed relative error vs the closed form). "
              "Each impact is simulated over %.4g s (3 t_c: approach, contact, free flight). Wall time: min of %d "
              "run(s) of the case, step() only, all phases summed.\n\n",
              phases, closed["impact_window_s"].get<double>(), repeat);
  std::printf("| backend | case | setting | dt (s) | e | t_c (s) | contact steps x dt (s) | dv_t (m/s) | omega' (rad/s) "
              "| beta | steps | wall time (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& r : rows)
    std::printf("| %s | %s | %s | %.4g | %s | %s | %s | %s | %s | %s | %ld | %.3g |\n", r.backend.c_str(),
                r.case_name.c_str(), r.setting.c_str(), r.dt_s, cell(r, "e", "%.5f").c_str(), cell(r, "t_c").c_str(),
                cell(r, "t_c_steps").c_str(), cell(r, "dvt").c_str(), cell(r, "omega").c_str(),
                cell(r, "beta", "%.4f").c_str(), r.steps, r.wall_time_s);
  std::printf("\nTime to reach |e error| < eps (%s, cheapest setting):\n\n", kTimeToErrorCase);
  std::printf("| backend | eps | setting | rel. error | wall time (s) |\n|---|---|---|---|---|\n");
  for (const auto& t : tte) {
    if (t.row)
      std::printf("| %s | %s | %s | %+.2e | %.3g |\n", t.backend.c_str(), eps_label(t.eps).c_str(),
                  t.row->setting.c_str(), t.row->find("e")->rel_error, t.row->wall_time_s);
    else
      std::printf("| %s | %s | not reached | | not reached |\n", t.backend.c_str(), eps_label(t.eps).c_str());
  }
  for (const BackendEntry& entry : backend_table()) {
    if (!entry.rigid || !settings.contains(entry.name)) continue;
    const json& b = settings[entry.name];
    std::printf("\n%s: e_pp = %s, e_pw = %s (%s). Restitution threshold %s m/s, not set explicitly (%s); "
                "the slowest normal impact here is 0.0889 m/s. t_c is not defined for rigid impulse contacts: "
                "contact steps x dt is reported, its error is n/a.\n",
                entry.display_name.c_str(), b["restitution_pp"].dump().c_str(), b["restitution_pw"].dump().c_str(),
                b["restitution_source"].get<std::string>().c_str(), b["restitution_threshold_m_s"].dump().c_str(),
                b["restitution_threshold_source"].get<std::string>().c_str());
  }
  std::printf("\nCSV: %s\n", csv.string().c_str());
}

}  // namespace

int command_precision(const PrecisionArgs& a) {
  if (a.repeat < 1) throw SpecError("--repeat", "must be >= 1, got " + std::to_string(a.repeat));
  std::vector<const BackendEntry*> backends;
  if (a.backend.empty())
    for (const auto& b : backend_table()) backends.push_back(&b);
  else
    backends.push_back(&find_backend(a.backend, "--backend"));
  if (a.out.empty()) throw SpecError("--out", "must not be empty");

  PrecisionOptions opt;
  opt.repeat = a.repeat;
  std::vector<PrecisionRow> rows;
  json settings = json::object();
  for (const BackendEntry* b : backends) {
    settings[b->name] = precision_backend_settings(*b);
    for (const auto& c : precision_cases())
      for (double f : opt.fractions) rows.push_back(run_precision_case(*b, c, f, opt));
  }
  std::vector<TimeToError> tte;
  for (const BackendEntry* b : backends)
    for (double eps : kPrecisionEpsilons) tte.push_back(time_to_error(rows, b->name, eps));

  const std::filesystem::path dir(a.out);
  std::filesystem::create_directories(dir);
  const std::filesystem::path csv = dir / "contact_precision.csv";
  write_file_atomic(csv, precision_csv(rows, tte));

  const json closed = precision_closed_forms();
  if (a.json) {
    json out = {{"rows", precision_rows_json(rows)},
                {"time_to_error", time_to_error_json(tte)},
                {"closed_forms", closed},
                {"backend_settings", settings},
                {"repeat", a.repeat},
                {"phases", opt.phases},
                {"wall_time", "min over the repeats of the summed step() time of all onset phases (steady_clock)"},
                {"csv", csv.string()},
                {"host", host_info()},
                {"build", SHAKER_BUILD_FLAGS},
                {"version", git_describe()}};
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  print_markdown(rows, tte, closed, settings, csv, a.repeat, opt.phases);
  json host = host_info();
  std::printf("Load average %s (timings under load), build: %s\n",
              host.value("load_average", json::array()).dump().c_str(), SHAKER_BUILD_FLAGS);
  return kExitOk;
}

}  // namespace shaker
