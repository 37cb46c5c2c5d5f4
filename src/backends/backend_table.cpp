#include "backends/backend_table.h"

#include "box2d_backend/box2d_backend.h"
#include "box2d_backend/box2d_entry.h"
#include "native_backend/native_backend.h"
#include "native_backend/native_entry.h"
#include "util/spec_error.h"

namespace shaker {

const std::vector<BackendEntry>& backend_table() {
  static const std::vector<BackendEntry> table = {
      {.name = "native",
       .display_name = "native",
       .description = "soft-sphere DEM: the paper's contact model and the other models of the table",
       .rigid = false,
       .exact_restart = true,
       // shaker bench experiments/baseline.json --cycles 3 --threads 1: 7.7-7.9 ns; /usr/bin/time -f %M
       // of the baseline at 1 000 and 16 000 particles: 1.4 kB a particle above 7 MB.
       .reference_ns_per_particle_step = 8,
       .reference_bytes_per_particle = 1400,
       .create = create_native_backend,
       .describe = describe_native,
       .ignored_fields = native_ignored_fields,
       .used_fields = native_used_fields,
       .check_scene = check_native_scene,
       .set_time_step_fraction = set_native_time_step_fraction,
       .half_step = native_half_step,
       .accuracy_setting = native_accuracy_setting},
      {.name = "box2d",
       .display_name = "Box2D",
       .description = "Box2D 2.4.1: rigid circles, impulse-based contacts, kinematic container",
       .rigid = true,
       .exact_restart = false,  // Box2D keeps its contact cache and broad-phase tree to itself
       // The committed Table 1 records (results/experiments/inclined_walls, result.json
       // ns_per_particle_step, two runs at a time): 2.4 us; resident memory as for native: 2.2 kB.
       .reference_ns_per_particle_step = 2400,
       .reference_bytes_per_particle = 2200,
       .create = create_box2d_backend,
       .describe = describe_box2d,
       .ignored_fields = box2d_ignored_fields,
       .used_fields = box2d_used_fields,
       .check_scene = check_box2d_scene,
       .set_time_step_fraction = set_box2d_time_step_fraction,
       .half_step = box2d_half_step,
       .accuracy_setting = box2d_accuracy_setting},
  };
  return table;
}

const BackendEntry& find_backend(const std::string& name, const std::string& path) {
  std::vector<std::string> names;
  for (const auto& b : backend_table()) {
    if (b.name == name) return b;
    names.push_back(b.name);
  }
  std::string hint = did_you_mean(name, names), allowed;
  for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
  throw SpecError(path, "unknown backend \"" + name + "\"" + (hint.empty() ? "" : "; did you mean \"" + hint + "\"?") +
                            " (allowed: " + allowed + ")");
}

}  // namespace shaker
