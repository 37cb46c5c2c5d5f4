#include "app/run_summary.h"

#include <cstdio>
#include <sstream>

namespace shaker {

namespace {
std::string fmt(double v, const char* f = "%.3g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
}  // namespace

std::string summarize_result(const std::string& label, const nlohmann::json& r) {
  std::ostringstream s;
  s << label << ": status " << r.value("status", "?") << ", backend " << r.value("backend", "?") << ", "
    << r.value("particles", 0) << " particles, " << r.value("steps", 0L) << " steps in "
    << fmt(r.value("wall_time_s", 0.0)) << " s (" << fmt(r.value("ns_per_particle_step", 0.0)) << " ns/particle-step)\n";
  if (r.contains("failure")) s << "  failure: " << r["failure"].value("message", "") << "\n";
  const auto& o = r.value("observables", nlohmann::json::object());
  if (o.contains("convection")) {
    for (const char* side : {"left", "right"}) {
      if (!o["convection"].contains(side)) continue;
      const auto& c = o["convection"][side];
      s << "  " << side << " wall: direction " << c.value("direction", "?") << ", J = " << fmt(c.value("J_per_cycle", 0.0))
        << " /cycle, w/d = " << fmt(c.value("w_over_d", 0.0)) << ", h/d = " << fmt(c.value("h_over_d", 0.0)) << "\n";
    }
  }
  if (o.contains("wall_shear")) {
    const auto& w = o["wall_shear"];
    s << "  side-wall drag: net " << fmt(w.value("net_tangential_N", 0.0)) << " N, down/up impulse ratio "
      << fmt(w.value("down_up_ratio", 0.0)) << "\n";
  }
  if (o.contains("momentum_closure") && o["momentum_closure"].contains("ratio"))
    s << "  momentum closure: " << fmt(o["momentum_closure"].value("ratio", 0.0), "%.5f") << "\n";
  return s.str();
}

}  // namespace shaker
