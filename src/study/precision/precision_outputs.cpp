#include "study/precision/precision_outputs.h"

#include <cmath>
#include <cstdio>

#include "backends/backend_table.h"
#include "util/number_format.h"

namespace shaker {

using nlohmann::json;

namespace {

std::string num(double x, const char* format = "%.10g") { return format_finite(x, format); }

/// printf into a string (the Markdown lines).
template <typename... Args>
std::string text(const char* format, Args... args) {
  const int n = std::snprintf(nullptr, 0, format, args...);
  std::string s(static_cast<std::size_t>(n > 0 ? n : 0), '\0');
  std::snprintf(s.data(), s.size() + 1, format, args...);
  return s;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

json num_json(double x) { return std::isfinite(x) ? json(x) : json("n/a"); }

/// "measured (error)" for a Markdown cell; "" when the row has no such quantity.
std::string cell(const PrecisionRow& r, const char* name, const char* fmt = "%.5g") {
  const PrecisionQuantity* q = r.find(name);
  if (!q) return "";
  return num(q->measured, fmt) + " (" + num(q->rel_error, "%+.1e") + ")";
}

}  // namespace

std::string precision_number(double x, const char* format) { return num(x, format); }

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

std::string precision_csv(const std::vector<PrecisionRow>& rows, const std::vector<TimeToError>& tte) {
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

json precision_rows_json(const std::vector<PrecisionRow>& rows) {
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

json time_to_error_json(const std::vector<TimeToError>& tte) {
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

std::string precision_markdown(const std::vector<PrecisionRow>& rows, const std::vector<TimeToError>& tte,
                    const json& closed, const json& settings, const std::filesystem::path& csv, int repeat,
                    int phases) {
  std::string out;
  const json& p = closed["pair"];
  const json& w = closed["wall"];
  const json& o = closed["oblique_sliding"];
  out += text("## Contact-level work-precision\n\n");
  out += text("Closed forms (linear spring-dashpot, unclamped, v = %.4g m/s): pair e = %.6f, t_c = %.6g s; "
              "wall e = %.6f, t_c = %.6g s, e_c = %.6f.\n",
              closed["impact_speed_m_s"].get<double>(), p["e"].get<double>(), p["t_c_s"].get<double>(),
              w["e"].get<double>(), w["t_c_s"].get<double>(), w["e_compressive"].get<double>());
  out += text("oblique_sliding: 45 deg, mu_pw = %.3g (sliding check 3.5 mu (1+e*) v_n / u_t0 = %.3f native, "
              "%.3f Box2D, < 1: slides throughout).\n",
              o["mu_pw"].get<double>(), o["sliding_ratio_native"].get<double>(),
              o["sliding_ratio_box2d"].get<double>());
  out += text("Cells: measured mean over %d contact-onset phases (signed relative error vs the closed form). "
              "Each impact is simulated over %.4g s (3 t_c: approach, contact, free flight). Wall time: min of %d "
              "run(s) of the case, step() only, all phases summed.\n\n",
              phases, closed["impact_window_s"].get<double>(), repeat);
  out += text("| backend | case | setting | dt (s) | e | t_c (s) | contact steps x dt (s) | dv_t (m/s) | omega' (rad/s) "
              "| beta | steps | wall time (s) |\n");
  out += text("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& r : rows)
    out += text("| %s | %s | %s | %.4g | %s | %s | %s | %s | %s | %s | %ld | %.3g |\n", r.backend.c_str(),
                r.case_name.c_str(), r.setting.c_str(), r.dt_s, cell(r, "e", "%.5f").c_str(), cell(r, "t_c").c_str(),
                cell(r, "t_c_steps").c_str(), cell(r, "dvt").c_str(), cell(r, "omega").c_str(),
                cell(r, "beta", "%.4f").c_str(), r.steps, r.wall_time_s);
  out += text("\nTime to reach |e error| < eps (%s, cheapest setting):\n\n", kTimeToErrorCase);
  out += text("| backend | eps | setting | rel. error | wall time (s) |\n|---|---|---|---|---|\n");
  for (const auto& t : tte) {
    if (t.row)
      out += text("| %s | %s | %s | %+.2e | %.3g |\n", t.backend.c_str(), eps_label(t.eps).c_str(),
                  t.row->setting.c_str(), t.row->find("e")->rel_error, t.row->wall_time_s);
    else
      out += text("| %s | %s | not reached | | not reached |\n", t.backend.c_str(), eps_label(t.eps).c_str());
  }
  for (const BackendEntry& entry : backend_table()) {
    if (!entry.rigid || !settings.contains(entry.name)) continue;
    const json& b = settings[entry.name];
    out += text("\n%s: e_pp = %s, e_pw = %s (%s). Restitution threshold %s m/s, not set explicitly (%s); "
                "the slowest normal impact here is 0.0889 m/s. t_c is not defined for rigid impulse contacts: "
                "contact steps x dt is reported, its error is n/a.\n",
                entry.display_name.c_str(), b["restitution_pp"].dump().c_str(), b["restitution_pw"].dump().c_str(),
                b["restitution_source"].get<std::string>().c_str(), b["restitution_threshold_m_s"].dump().c_str(),
                b["restitution_threshold_source"].get<std::string>().c_str());
  }
  out += text("\nCSV: %s\n", csv.string().c_str());
  return out;
}

}  // namespace shaker
