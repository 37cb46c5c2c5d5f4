// `shaker bench`: times the shaking bed over whole cycles from a warmed-up state (side-wall
// contacts vary through the cycle, so partial cycles mislead), with and without the spec's
// observers, and prints ns per particle-step. A benchmark, not a test: numbers depend on the machine.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "backends/backend_table.h"
#include "app/cli.h"
#include "app/commands.h"
#include "observe/observer.h"
#include "run/measure_loop.h"
#include "run/run.h"
#include "scene/scene_json.h"
#include "util/build_info.h"
#include "util/host_info.h"
#include "util/numerical_error.h"
#include "util/spec_error.h"

namespace shaker {

namespace {

struct Timing {
  double ns_per_particle_step = 0, contacts_per_particle_step = 0;
  long steps = 0, rebuilds = 0;
};

}  // namespace

int command_bench(const BenchArgs& a) {
  std::string file = a.spec.empty() ? "experiments/baseline.json" : a.spec;
  nlohmann::json spec = load_json_file(file);
  for (const auto& s : a.sets) apply_override(spec, s);
  Scene scene = parse_scene(spec);
  scene.allow_unstable = a.allow_unstable;  // creating the backend runs its time-step check
  if (!scene.vibration.active()) throw SpecError("/vibration", "bench needs a vibrated scene (whole cycles are timed)");
  const BackendEntry& entry = find_backend(a.backend, "--backend");
  auto backend = entry.create(scene, a.threads);
  const long spc = std::lround(1.0 / scene.vibration.frequency / backend->dt());
  const int n = [&] { ParticleState s; backend->read_state(s); return static_cast<int>(s.size()); }();

  // Warm-up: settle for the spec's minimum time, then two shaken cycles.
  backend->advance(std::lround(std::max(scene.run.settle.min_time, 0.05) / backend->dt()));
  backend->start_vibration();
  backend->advance(2 * spc);
  // A run that a guard stopped is not timed: its steps would be no-ops.
  auto stop_if_failed = [&]() {
    if (const NumericalFailure* f = backend->failure())
      throw NumericalError("bench: the " + entry.name + " backend stopped at step " + std::to_string(f->step) + ": " + f->message);
  };
  stop_if_failed();

  auto time_cycles = [&](bool with_observers) {
    std::vector<std::unique_ptr<Observer>> observers;
    if (with_observers) {
      observers = make_observers(scene);
      RunContext ctx = make_run_context(scene, *backend, spc, 0);
      ctx.measure_cycles = a.cycles;
      for (auto& o : observers) o->begin(ctx);
    }
    long rebuilds0 = backend->neighbour_rebuilds();
    auto t0 = std::chrono::steady_clock::now();
    double contacts = 0;
    MeasureLoop loop(*backend, observers, spc);
    loop.run(a.cycles, &contacts);
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stop_if_failed();
    backend->record_wall_loads(false);
    Timing t;
    t.steps = a.cycles * spc;
    t.ns_per_particle_step = s * 1e9 / (static_cast<double>(t.steps) * n);
    t.contacts_per_particle_step = contacts / (static_cast<double>(t.steps) * n);
    t.rebuilds = backend->neighbour_rebuilds() - rebuilds0;
    return t;
  };

  std::vector<Timing> bare, obs;
  for (int r = 0; r < a.repeat; ++r) {  // alternate, so a machine speed change hits both alike
    bare.push_back(time_cycles(false));
    obs.push_back(time_cycles(true));
  }
  auto stats = [](std::vector<Timing> v) {
    std::sort(v.begin(), v.end(), [](auto& x, auto& y) { return x.ns_per_particle_step < y.ns_per_particle_step; });
    return std::pair{v.front(), v[v.size() / 2]};
  };
  auto [bmin, bmed] = stats(bare);
  auto [omin, omed] = stats(obs);
  // Over all the bare repeats (not the fastest one's): the same figures on any thread count when
  // the backend's bits do not depend on it.
  double contacts = 0;
  long rebuilds = 0;
  for (const Timing& t : bare) contacts += t.contacts_per_particle_step / a.repeat, rebuilds += t.rebuilds;
  const double rebuilds_per_repeat = static_cast<double>(rebuilds) / a.repeat;
  nlohmann::json host = host_info();
  nlohmann::json out = {{"backend", entry.name},
                        {"spec", file},
                        {"particles", n},
                        {"dt_s", backend->dt()},
                        {"steps_per_cycle", spc},
                        {"cycles_per_repeat", a.cycles},
                        {"repeats", a.repeat},
                        {"threads", a.threads},
                        {"ns_per_particle_step", {{"min", bmin.ns_per_particle_step}, {"median", bmed.ns_per_particle_step}}},
                        {"ns_per_particle_step_with_observers",
                         {{"min", omin.ns_per_particle_step}, {"median", omed.ns_per_particle_step}}},
                        {"observer_overhead", omin.ns_per_particle_step / bmin.ns_per_particle_step - 1},
                        {"us_per_step", bmin.ns_per_particle_step * n / 1000},
                        {"s_per_simulated_cycle", bmin.ns_per_particle_step * n * spc * 1e-9},
                        {"contacts_per_particle_step", contacts},
                        {"neighbour_rebuilds_per_repeat", rebuilds_per_repeat},
                        {"host", host},
                        {"memory_bytes_per_particle", backend->active().value("memory_bytes_per_particle", 0.0)},
                        {"build", SHAKER_BUILD_FLAGS},
                        {"version", git_describe()}};
  if (a.json) {
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::printf("shaker bench: %s backend, %d particles, %ld steps/cycle, %d cycles x %d repeats, %d thread(s)\n",
              entry.name.c_str(), n, spc, a.cycles, a.repeat, a.threads);
  std::printf("  ns per particle-step      min %.2f  median %.2f   (%.1f us/step, %.3f s per simulated cycle)\n",
              bmin.ns_per_particle_step, bmed.ns_per_particle_step, bmin.ns_per_particle_step * n / 1000,
              bmin.ns_per_particle_step * n * spc * 1e-9);
  std::printf("  with the spec's observers min %.2f  median %.2f   (overhead %+.1f %%)\n", omin.ns_per_particle_step,
              omed.ns_per_particle_step, 100 * (omin.ns_per_particle_step / bmin.ns_per_particle_step - 1));
  std::printf("  contacts per particle-step %.4f, neighbour rebuilds per repeat %.1f (means over the repeats)\n", contacts,
              rebuilds_per_repeat);
  if (out["memory_bytes_per_particle"].get<double>() > 0)
    std::printf("  memory %.0f bytes per particle\n", out["memory_bytes_per_particle"].get<double>());
  std::printf("  load average %s, build: %s\n", host.value("load_average", nlohmann::json::array()).dump().c_str(),
              SHAKER_BUILD_FLAGS);
  return kExitOk;
}

}  // namespace shaker
