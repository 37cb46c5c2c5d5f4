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

#include "app/backend_table.h"
#include "app/cli.h"
#include "app/contact_precision.h"
#include "report/atomic_write.h"
#include "run/run.h"
#include "util/build_info.h"
#include "util/spec_error.h"

namespace shaker {

namespace {

using nlohmann::json;

const double kEpsilons[] = {1e-2, 1e-3};
const char* const kTimeToErrorCase = "normal_pair";

std::string num(double x, const char* fmt = "%.10g") {
  if (!std::isfinite(x)) return "n/a";
  char buf[48];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

json num_json(double x) { return std::isfinite(x) ? json(x) : json("n/a"); }

/// The cheapest (fewest steps) setting of `case_name` whose |e error| is below eps.
struct TimeToError {
  std::string backend;
  double eps = 0;
  const PrecisionRow* row = nullptr;  ///< null: not reached
};

TimeToError time_to_error(const std::vector<PrecisionRow>& rows, const std::string& backend, double eps) {
  TimeToError t{backend, eps, nullptr};
  for (const auto& r : rows) {
    if (r.backend != backend || r.case_name != kTimeToErrorCase) continue;
    const PrecisionQuantity* e = r.find("e");
    if (!e || !(std::abs(e->rel_error) < eps)) continue;
    if (!t.row || r.steps < t.row->steps) t.row = &r;
  }
  return t;
}

std::string eps_label(double eps) { return num(eps, "%.0e"); }

std::string csv_text(const std::vector<PrecisionRow>& rows, const std::vector<TimeToError>& tte) {
  std::string s =
      "backend,case,setting,fraction_of_t_c,dt_s,quantity,unit,measured,sd_over_phases,closed_form,rel_error,"
      "phases,steps,contact_steps_per_impact,wall_time_s,note\n";
  for (const auto& r : rows)
    for (const auto& q : r.quantities)
      s += r.backend + "," + r.case_name + "," + r.setting + "," + num(r.fraction) + "," + num(r.dt_s) + "," + q.name +
           "," + q.unit + "," + num(q.measured) + "," + num(q.sd) + "," + num(q.closed_form) + "," +
           num(q.rel_error) + "," + std::to_string(r.phases) + "," + std::to_string(r.steps) + "," +
           num(r.contact_steps) + "," + num(r.wall_time_s) + "," + csv_field(q.note) + "\n";
  for (const auto& t : tte) {
    const std::string q = "time_to_e_error_below_" + eps_label(t.eps);
    const std::string note = std::string("cheapest setting (fewest steps) with |e error| < eps on ") +
                             kTimeToErrorCase + "; measured = its wall time; closed_form column = eps";
    if (!t.row) {
      s += t.backend + "," + kTimeToErrorCase + ",not reached,n/a,n/a," + q + ",s,not reached,n/a," + num(t.eps) +
           ",n/a,n/a,n/a,n/a,not reached," + csv_field(note) + "\n";
      continue;
    }
    const PrecisionRow& r = *t.row;
    s += t.backend + "," + kTimeToErrorCase + "," + r.setting + "," + num(r.fraction) + "," + num(r.dt_s) + "," + q +
         ",s," + num(r.wall_time_s) + ",n/a," + num(t.eps) + "," + num(r.find("e")->rel_error) + "," +
         std::to_string(r.phases) + "," + std::to_string(r.steps) + "," + num(r.contact_steps) + "," +
         num(r.wall_time_s) + "," + csv_field(note) + "\n";
  }
  return s;
}

json rows_json(const std::vector<PrecisionRow>& rows) {
  json out = json::array();
  for (const auto& r : rows) {
    json q = json::object();
    for (const auto& x : r.quantities) {
      q[x.name] = {{"measured", x.measured}, {"sd_over_phases", x.sd}, {"closed_form", num_json(x.closed_form)},
                   {"rel_error", num_json(x.rel_error)}, {"unit", x.unit}};
      if (!x.note.empty()) q[x.name]["note"] = x.note;
    }
    out.push_back({{"backend", r.backend}, {"case", r.case_name}, {"setting", r.setting},
                   {"fraction_of_t_c", r.fraction}, {"dt_s", r.dt_s}, {"phases", r.phases}, {"steps", r.steps},
                   {"contact_steps_per_impact", r.contact_steps}, {"wall_time_s", r.wall_time_s},
                   {"quantities", q}});
  }
  return out;
}

json tte_json(const std::vector<TimeToError>& tte) {
  json out = json::array();
  for (const auto& t : tte) {
    json j = {{"backend", t.backend}, {"case", kTimeToErrorCase}, {"quantity", "e"}, {"eps", t.eps},
              {"reached", t.row != nullptr}};
    if (t.row) {
      j["setting"] = t.row->setting;
      j["fraction_of_t_c"] = t.row->fraction;
      j["dt_s"] = t.row->dt_s;
      j["steps"] = t.row->steps;
      j["wall_time_s"] = t.row->wall_time_s;
      j["rel_error"] = t.row->find("e")->rel_error;
    } else {
      j["wall_time_s"] = "not reached";
    }
    out.push_back(j);
  }
  return out;
}

/// "measured (error)" for a Markdown cell; "" when the row has no such quantity.
std::string cell(const PrecisionRow& r, const char* name, const char* fmt = "%.5g") {
  const PrecisionQuantity* q = r.find(name);
  if (!q) return "";
  return num(q->measured, fmt) + " (" + num(q->rel_error, "%+.1e") + ")";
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
  if (settings.contains("box2d")) {
    const json& b = settings["box2d"];
    std::printf("\nBox2D: e_pp = %s, e_pw = %s (%s). Restitution threshold %s m/s, not set explicitly (%s); "
                "the slowest normal impact here is 0.0889 m/s. t_c is not defined for rigid impulse contacts: "
                "contact steps x dt is reported, its error is n/a.\n",
                b["restitution_pp"].dump().c_str(), b["restitution_pw"].dump().c_str(),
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
    for (double eps : kEpsilons) tte.push_back(time_to_error(rows, b->name, eps));

  const std::filesystem::path dir(a.out);
  std::filesystem::create_directories(dir);
  const std::filesystem::path csv = dir / "contact_precision.csv";
  write_file_atomic(csv, csv_text(rows, tte));

  const json closed = precision_closed_forms();
  if (a.json) {
    json out = {{"rows", rows_json(rows)},
                {"time_to_error", tte_json(tte)},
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
