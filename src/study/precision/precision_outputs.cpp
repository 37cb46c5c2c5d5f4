#include "study/precision/precision_outputs.h"

#include <cmath>

#include "util/number_format.h"

namespace shaker {

using nlohmann::json;

namespace {

std::string num(double x, const char* format = "%.10g") { return format_finite(x, format); }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

json num_json(double x) { return std::isfinite(x) ? json(x) : json("n/a"); }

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

}  // namespace shaker
