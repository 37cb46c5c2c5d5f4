#include "app/validate_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "backends/backend_table.h"
#include "util/number_format.h"

namespace shaker {
namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The process without particles (resident memory of a 1 000-particle run less its particles).
constexpr double kBaseBytes = 7e6;

double number(const json& j, std::initializer_list<const char*> path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return kNaN;
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : kNaN;
}

std::string text(const json& j, std::initializer_list<const char*> path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return "";
    p = &(*p)[k];
  }
  return p->is_string() ? p->get<std::string>() : p->dump();
}

std::string g(double x, const char* f = "%.4g") { return format_finite(x, f); }
// A time in the unit a person reads it in.
std::string seconds(double s) {
  if (!std::isfinite(s)) return "n/a";
  if (s < 1e-3) return g(s * 1e6, "%.4g") + " µs";
  if (s < 1) return g(s * 1e3, "%.4g") + " ms";
  if (s < 120) return g(s, "%.3g") + " s";
  if (s < 7200) return g(s / 60, "%.3g") + " min";
  return g(s / 3600, "%.3g") + " h";
}
std::string bytes(double b) {
  if (b < 1e9) return g(b / 1e6, "%.3g") + " MB";
  return g(b / 1e9, "%.3g") + " GB";
}
// A length in the unit a person reads it in (the scene's own unit is the metre).
std::string mm(double m) {
  if (std::abs(m) >= 1) return g(m, "%.4g") + " m";
  if (std::abs(m) >= 1e-3 || m == 0) return g(m * 1e3, "%.4g") + " mm";
  return g(m * 1e6, "%.4g") + " µm";
}

void line(std::ostringstream& o, const std::string& label, const std::string& value) {
  o << "  " << label << std::string(label.size() < 14 ? 14 - label.size() : 1, ' ') << value << "\n";
}

// Cycles a run steps through: warm-up plus measured cycles, and under run.until each longer round
// again from the start (each round is a complete run), up to the rule's cap.
struct Rounds {
  double cycles = kNaN;
  int rounds = 1;
};
Rounds stepped_cycles(const json& run) {
  const double warm = number(run, {"warmup_cycles"}), measure = number(run, {"measure_cycles"});
  if (!std::isfinite(warm) || !std::isfinite(measure)) return {};
  const double cap = number(run, {"until", "max_cycles"});
  if (!std::isfinite(cap) || cap <= measure || measure <= 0) return {warm + measure, 1};
  Rounds r{0, 0};
  for (double c = measure;; c = std::min(2 * c, cap)) {
    r.cycles += warm + c;
    ++r.rounds;
    if (c >= cap || r.rounds > 64) break;
  }
  return r;
}

}  // namespace

RunEstimate estimate_run(const json& point) {
  const json& s = point["scene"];
  const std::string backend = text(s, {"backend"});
  const json& b = point["backends"].contains(backend) ? point["backends"][backend] : json::object();
  const double n = number(s, {"particles", "count"});
  const double dt = number(b, {"time_step", "dt_s"});
  const double spc = number(b, {"time_step", "steps_per_cycle"});
  const double settle = number(s, {"run", "settle", "max_time"});
  const Rounds r = stepped_cycles(s["run"]);
  double steps = (std::isfinite(settle) && dt > 0 ? r.rounds * settle / dt : 0) + r.cycles * spc;
  if (!s["vibration"].contains("frequency") || number(s, {"vibration", "frequency"}) == 0) {
    const double duration = number(s, {"run", "duration"});
    steps = dt > 0 && std::isfinite(duration) ? duration / dt : kNaN;
  }
  const BackendEntry& entry = find_backend(backend, "/backend");
  RunEstimate e;
  e.seconds = n * steps * entry.reference_ns_per_particle_step * 1e-9;
  e.bytes = kBaseBytes + n * entry.reference_bytes_per_particle;
  return e;
}

std::string validate_point_summary(const json& point, bool detail) {
  std::ostringstream o;
  const json& s = point["scene"];
  const std::string backend = text(s, {"backend"});
  const json& b = point["backends"].contains(backend) ? point["backends"][backend] : json::object();
  const json& law = b.contains("contact_law") ? b["contact_law"] : json::object();
  const std::string model = law.contains("name") ? text(law, {"name"}) : text(b, {"contact_model"});
  const double gamma = number(s, {"vibration", "gamma"});
  const double spc = number(b, {"time_step", "steps_per_cycle"});
  const double dt = number(b, {"time_step", "dt_s"}), bound = number(b, {"time_step", "dt_stable_s"});
  const RunEstimate cost = estimate_run(point);
  const json& warnings = point.contains("warnings") ? point["warnings"] : json::array();
  if (!detail) {
    o << "  " << text(point, {"id"}) << ": " << backend << "/" << model << ", Γ " << g(gamma, "%.3g") << ", "
      << g(spc, "%.0f") << " steps/cycle";
    if (std::isfinite(bound) && dt > 0) o << ", stable margin " << g(bound / dt, "%.2g") << "×";
    o << ", ~" << seconds(cost.seconds);
    if (!warnings.empty()) o << ", " << warnings.size() << " warning(s)";
    o << "\n";
    for (const auto& w : warnings) o << "      ! " << text(w, {"field"}) << ": " << text(w, {"message"}) << "\n";
    return o.str();
  }
  if (!warnings.empty()) o << warnings.size() << " warning(s), listed at the end\n";
  const bool vibrated = number(s, {"vibration", "frequency"}) > 0;
  const bool container = s.contains("container") && s["container"].is_object();
  if (point.contains("values") && !point["values"].empty()) o << "point " << text(point, {"id"}) << "\n";
  if (s.contains("description") && !text(s, {"description"}).empty()) o << "  " << text(s, {"description"}) << "\n";
  o << "scene\n";
  const json& p = s["particles"];
  const double d = number(p, {"d_mean"});
  std::string discs = g(number(p, {"count"}), "%.0f") + " discs, d " +
                      (p.value("explicit_list", false) ? "from the list" :
                       mm(number(p, {"diameter", "min"})) + " – " + mm(number(p, {"diameter", "max"}))) +
                      " (mean " + mm(d) + "), " + g(number(p, {"density"})) + " kg/m³, " + text(p, {"inertia"}) + " inertia";
  std::replace(discs.begin(), discs.end(), '_', '-');
  if (p.value("packing", std::string()) == "triangular") discs += ", placed touching on a triangular lattice";
  line(o, "particles", discs);
  if (s.contains("container") && s["container"].is_object()) {
    const json& c = s["container"];
    std::string walls = "W = " + mm(number(c, {"width"})) + " (" + g(number(c, {"width"}) / d, "%.3g") +
                        " d), walls " + mm(number(c, {"wall_height"})) + " high";
    if (c.contains("wall_tilt_deg")) {
      const double l = number(c, {"wall_tilt_deg", "left"}), r = number(c, {"wall_tilt_deg", "right"});
      walls += l == r ? ", both walls leaning " + g(l) + "° (outward > 0)"
                      : ", walls leaning " + g(l) + "° (left) and " + g(r) + "° (right), outward > 0";
    }
    line(o, "container", walls);
  }
  if (number(s, {"vibration", "frequency"}) > 0)
    line(o, "vibration", "f = " + g(number(s, {"vibration", "frequency"})) + " Hz, a = " +
                             mm(number(s, {"vibration", "amplitude"})) + " (a/d " +
                             g(number(s, {"vibration", "amplitude_over_d"}), "%.3g") + "), Γ = " + g(gamma, "%.3g") +
                             ", a ω = " + g(number(s, {"vibration", "a_omega_m_s"}), "%.3g") + " m/s");
  else
    line(o, "vibration", container ? "none (a still container)" : "none");
  const json& run = s["run"];
  std::string length = !vibrated ? "a still scene of " + seconds(number(run, {"duration"})) +
                                       (container ? " after settling" : "")
                                 : "settle " + g(number(run, {"settle", "min_time"})) + " – " + g(number(run, {"settle", "max_time"})) +
                       " s, " + g(number(run, {"warmup_cycles"}), "%.0f") + " warm-up + " +
                       g(number(run, {"measure_cycles"}), "%.0f") + " measured cycles";
  if (vibrated && run.contains("until")) length += ", until the intervals are tight (at most " + g(number(run, {"until", "max_cycles"}), "%.0f") + ")";
  line(o, "run", length);
  std::string obs;
  for (const auto& x : s["observables"]) obs += (obs.empty() ? "" : ", ") + (x.is_string() ? x.get<std::string>() : x.dump());
  line(o, "observables", obs.empty() ? "none" : obs);

  o << backend << " backend, " << model;
  if (!text(law, {"description"}).empty()) o << " (" << text(law, {"description"}) << ")";
  else if (!text(b, {"contact_model_description"}).empty()) o << " (" << text(b, {"contact_model_description"}) << ")";
  o << "\n";
  if (law.contains("mean_pair")) {
    line(o, "contact time", seconds(number(law, {"mean_pair", "contact_time_s"})) + " mean pair" +
                                (container ? ", " + seconds(number(law, {"mean_wall", "contact_time_s"})) + " mean particle on a wall" : ""));
    line(o, "restitution", "pair " + g(number(law, {"mean_pair", "restitution"}), "%.3f") + " (d_min pair " +
                               g(number(law, {"d_min_pair", "restitution"}), "%.3f") + ", d_max pair " +
                               g(number(law, {"d_max_pair", "restitution"}), "%.3f") + ")" +
                               (container ? ", wall " + g(number(law, {"mean_wall", "restitution"}), "%.3f") : ""));
  } else if (b.contains("materials")) {
    line(o, "restitution", "pair " + g(number(b, {"materials", "particle_particle", "restitution"}), "%.3f") + ", wall " +
                               g(number(b, {"materials", "particle_wall", "restitution"}), "%.3f") +
                               " (one value for every pair)");
  }
  std::string step = "dt = " + seconds(dt);
  if (std::isfinite(number(b, {"time_step", "dt_over_contact_time"})))
    step += " = " + g(number(b, {"time_step", "dt_over_contact_time"}), "%.3g") + " t_c";
  if (std::isfinite(spc) && vibrated) step += ", " + g(spc, "%.0f") + " steps per cycle";
  line(o, "time step", step);
  if (std::isfinite(bound))
    line(o, "stable bound", "dt < " + seconds(bound) + " (" + text(b, {"time_step", "stiffest_mode"}) + "): margin " +
                                g(bound / dt, "%.3g") + "×" + (b["time_step"].value("stable", true) ? "" : ", ABOVE THE BOUND"));
  line(o, "cost", "~" + seconds(cost.seconds) + " on one core" + (container ? " at most (settling to its time limit)" : "") +
                      ", ~" + bytes(cost.bytes) + " of memory (estimates from docs/performance.md)");
  for (const auto& [name, other] : point["backends"].items()) {
    if (name == backend) continue;
    if (other.contains("would_refuse"))
      line(o, name, "would refuse this scene: " + text(other, {"would_refuse"}));
    else
      line(o, name, "would run it" +
                        (vibrated ? " at " + g(number(other, {"time_step", "steps_per_cycle"}), "%.0f") + " steps per cycle"
                                  : " with dt = " + seconds(number(other, {"time_step", "dt_s"}))) +
                        (other.contains("ignored_fields") && !other["ignored_fields"].empty()
                             ? ", ignoring " + std::to_string(other["ignored_fields"].size()) + " field(s)"
                             : ""));
  }
  if (b.contains("ignored_fields") && !b["ignored_fields"].empty()) {
    std::string f;
    for (const auto& x : b["ignored_fields"]) f += (f.empty() ? "" : ", ") + x.get<std::string>();
    line(o, "ignored", f + " (the " + backend + " backend does not use them)");
  }
  if (point.contains("defaults_chosen") && !point["defaults_chosen"].empty()) {
    o << "defaults chosen for you\n";
    for (const auto& x : point["defaults_chosen"]) o << "  - " << x.get<std::string>() << "\n";
  }
  if (!warnings.empty()) {
    o << "warnings (legal, but likely a mistake)\n";
    for (const auto& w : warnings) o << "  ! " << text(w, {"field"}) << ": " << text(w, {"message"}) << "\n";
  }
  return o.str();
}

}  // namespace shaker
