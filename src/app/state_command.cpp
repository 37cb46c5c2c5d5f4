// shaker state FILE: what a state file holds (docs/restart.md), for people or as JSON.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/cli.h"
#include "app/commands.h"
#include "scene/saved_state.h"
#include "util/spec_error.h"
#include "util/state_archive.h"

namespace shaker {

int command_state(const StateArgs& a) {
  SavedState s;
  try {
    s = read_saved_state(a.file);
  } catch (const StateError& e) {
    throw SpecError("file", e.what());
  } catch (const nlohmann::json::exception& e) {
    throw SpecError("file", std::string("state file ") + a.file + " is damaged: " + e.what());
  }
  double dmin = 0, dmax = 0, top = 0;
  if (!s.particles.empty()) {
    dmin = dmax = s.particles[0].d;
    for (const auto& p : s.particles) dmin = std::min(dmin, p.d), dmax = std::max(dmax, p.d), top = std::max(top, p.y + 0.5 * p.d);
  }
  const bool exact_section = s.backend_state.is_object() && s.backend_state.contains("key");
  nlohmann::json out = {{"file", a.file},
                        {"format_version", SavedState::kVersion},
                        {"backend", s.backend},
                        {"phase", s.phase},
                        {"t_s", s.t},
                        {"steps", s.steps},
                        {"particles", s.particles.size()},
                        {"d_mean_m", s.d_mean},
                        {"d_min_m", dmin},
                        {"d_max_m", dmax},
                        {"bed_top_m", top},
                        {"container_y_m", s.container_y},
                        {"settle", s.settle},
                        {"settled_height_m", s.settled_height},
                        {"backend_section", exact_section ? s.backend_state["key"] : nlohmann::json(nullptr)},
                        {"checkpoint", s.run.is_object() && s.run.contains("key")
                                           ? nlohmann::json{{"warm_done_steps", s.run.value("warm_done", 0L)},
                                                            {"cycles_done", s.run.value("cycles_done", 0L)},
                                                            {"elapsed_s", s.run.value("elapsed_s", 0.0)}}
                                           : nlohmann::json(nullptr)},
                        {"saved_by", s.spec_summary}};
  if (a.json) {
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::printf("%s: %zu discs (d %.4g-%.4g mm, mean %.4g mm) saved by the %s backend at phase \"%s\"\n", a.file.c_str(),
              s.particles.size(), dmin * 1e3, dmax * 1e3, s.d_mean * 1e3, s.backend.c_str(), s.phase.c_str());
  std::printf("  clock        t = %.6g s, %ld steps; container at %.4g mm\n", s.t, s.steps, s.container_y * 1e3);
  if (s.settle.is_object() && s.settle.contains("settled"))
    std::printf("  settling     %s after %.3g s (kinetic energy per disc %.3g m g d); surface %.4g mm above the floor\n",
                s.settle.value("settled", false) ? "settled" : "NOT settled", s.settle.value("time_s", 0.0),
                s.settle.value("ke_per_particle_over_mgd", 0.0), s.settled_height * 1e3);
  if (exact_section) {
    // The key's own words: what a scene must share for the restart to be exact.
    const nlohmann::json& k = s.backend_state["key"];
    std::string model;
    if (k.contains("contact_law") && k["contact_law"].is_string()) {
      const nlohmann::json law = nlohmann::json::parse(k["contact_law"].get<std::string>(), nullptr, false);
      if (law.is_object()) model = law.value("name", "");
    }
    const double dt = k.contains("dt") && k["dt"].is_string() ? std::strtod(k["dt"].get<std::string>().c_str(), nullptr) : 0;
    std::printf("  restart      exact into a %s scene with the same dynamics: %s%s, dt = %.6g s, the same container%s\n",
                s.backend.c_str(), model.empty() ? "the same contact law" : ("contact model " + model + " with the same constants").c_str(),
                "", dt, k.contains("vibration") ? " and vibration (the container was moving)" : "; any vibration");
  }
  if (!out["checkpoint"].is_null())
    std::printf("  checkpoint   %ld measured cycles done, %.3g s of machine time before it\n", s.run.value("cycles_done", 0L),
                s.run.value("elapsed_s", 0.0));
  if (!s.spec_summary.empty()) std::printf("  saved by     %s\n", s.spec_summary.substr(0, 200).c_str());
  return kExitOk;
}

}  // namespace shaker
