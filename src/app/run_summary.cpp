#include "app/run_summary.h"

#include <cstdio>
#include <sstream>

#include "util/number_format.h"

namespace shaker {

namespace {
std::string fmt(double v, const char* f = "%.3g") { return format_number(v, f); }
/// A number from the record, or "n/a" when absent or null (undefined quantities are null).
std::string num(const nlohmann::json& j, const char* key, const char* f = "%.3g") {
  if (!j.contains(key) || !j[key].is_number()) return "n/a";
  return fmt(j[key].get<double>(), f);
}
}  // namespace

std::string summarize_result(const std::string& label, const nlohmann::json& r) {
  std::ostringstream s;
  s << label << ": status " << r.value("status", "?") << ", backend " << r.value("backend", "?") << ", "
    << r.value("particles", 0) << " particles, " << r.value("steps", 0L) << " steps in "
    << num(r, "wall_time_s") << " s (" << num(r, "ns_per_particle_step") << " ns/particle-step)\n";
  if (r.contains("failure")) s << "  failure: " << r["failure"].value("message", "") << "\n";
  const auto& o = r.value("observables", nlohmann::json::object());
  if (o.contains("convection")) {
    for (const char* side : {"left", "right"}) {
      if (!o["convection"].contains(side)) continue;
      const auto& c = o["convection"][side];
      s << "  " << side << " wall: direction " << (c.contains("direction") && c["direction"].is_string() ? c["direction"].get<std::string>() : "n/a")
        << ", J = " << num(c, "J_per_cycle") << " /cycle, w/d = " << num(c, "w_over_d") << ", h/d = " << num(c, "h_over_d")
        << ", h/H = " << num(c, "h_over_H") << "\n";
    }
  }
  if (o.contains("wall_shear")) {
    const auto& w = o["wall_shear"];
    s << "  side-wall drag: net " << num(w, "net_tangential_N") << " N, down/up impulse ratio " << num(w, "down_up_ratio")
      << "\n";
  }
  if (o.contains("momentum_closure") && o["momentum_closure"].contains("ratio"))
    s << "  momentum closure: " << num(o["momentum_closure"], "ratio", "%.5f") << "\n";
  return s.str();
}

}  // namespace shaker
