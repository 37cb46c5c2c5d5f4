#include "bench/bed_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "observe/observer.h"
#include "run/measure_loop.h"
#include "run/run.h"
#include "util/build_info.h"
#include "util/host_info.h"
#include "util/numerical_error.h"
#include "util/spec_error.h"

namespace shaker {

BedBench::BedBench(const Scene& scene, const BackendEntry& entry, int threads)
    : scene_(scene), backend_name_(entry.name), threads_(threads) {
  if (!scene.vibration.active()) throw SpecError("/vibration", "bench needs a vibrated scene (whole cycles are timed)");
  backend_ = entry.create(scene_, threads);
  steps_per_cycle_ = std::lround(1.0 / scene_.vibration.frequency / backend_->dt());
  ParticleState s;
  backend_->read_state(s);
  particles_ = static_cast<int>(s.size());
  // Warm-up: settle for the spec's minimum time, then the spec's warm-up cycles (at least two).
  backend_->advance(std::lround(std::max(scene_.run.settle.min_time, 0.05) / backend_->dt()));
  backend_->start_vibration();
  backend_->advance(std::max(2, scene_.run.warmup_cycles) * steps_per_cycle_);
  stop_if_failed();
  start_ = backend_->save_state();
}

BedBench::~BedBench() = default;
BedBench::BedBench(BedBench&&) noexcept = default;

double BedBench::dt() const { return backend_->dt(); }

double BedBench::memory_bytes_per_particle() const {
  return backend_->active().value("memory_bytes_per_particle", 0.0);
}

// A run that a guard stopped is not timed: its steps would be no-ops.
void BedBench::stop_if_failed() const {
  if (const NumericalFailure* f = backend_->failure())
    throw NumericalError("bench: the " + backend_name_ + " backend stopped at step " + std::to_string(f->step) + ": " +
                         f->message);
}

CycleTiming BedBench::time_cycles(int cycles, bool with_observers) {
  // Every repeat from the warmed state: bare and observed time the same cycles of the same bed.
  backend_->restore_state(start_);
  std::vector<std::unique_ptr<Observer>> observers;
  if (with_observers) {
    observers = make_observers(scene_);
    RunContext ctx = make_run_context(scene_, *backend_, steps_per_cycle_, 0);
    ctx.measure_cycles = cycles;
    for (auto& o : observers) o->begin(ctx);
  }
  const long rebuilds0 = backend_->neighbour_rebuilds();
  const auto t0 = std::chrono::steady_clock::now();
  double contacts = 0;
  MeasureLoop loop(*backend_, observers, steps_per_cycle_);
  loop.run(cycles, &contacts);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stop_if_failed();
  backend_->record_wall_loads(false);
  CycleTiming t;
  t.steps = cycles * steps_per_cycle_;
  const double particle_steps = static_cast<double>(t.steps) * particles_;
  t.ns_per_particle_step = s * 1e9 / particle_steps;
  t.contacts_per_particle_step = contacts / particle_steps;
  t.rebuilds = backend_->neighbour_rebuilds() - rebuilds0;
  return t;
}

namespace {

/// The fastest and the median (upper middle for an even count) of the timings.
std::pair<double, double> min_and_median(const std::vector<CycleTiming>& v) {
  std::vector<double> ns;
  for (const auto& t : v) ns.push_back(t.ns_per_particle_step);
  std::sort(ns.begin(), ns.end());
  return {ns.front(), ns[ns.size() / 2]};
}

}  // namespace

nlohmann::json bench_figures(const BedBench& bed, const std::vector<CycleTiming>& bare,
                             const std::vector<CycleTiming>& observed, int cycles, const std::string& spec_file) {
  const auto [bmin, bmed] = min_and_median(bare);
  const auto [omin, omed] = min_and_median(observed);
  // Over all the bare repeats (not the fastest one's): the same figures on any thread count when
  // the backend's bits do not depend on it.
  double contacts = 0;
  long rebuilds = 0;
  for (const CycleTiming& t : bare) contacts += t.contacts_per_particle_step / bare.size(), rebuilds += t.rebuilds;
  const int n = bed.particles();
  const long spc = bed.steps_per_cycle();
  return {{"backend", bed.backend_name()},
          {"spec", spec_file},
          {"particles", n},
          {"dt_s", bed.dt()},
          {"steps_per_cycle", spc},
          {"cycles_per_repeat", cycles},
          {"repeats", bare.size()},
          {"threads", bed.threads()},
          {"ns_per_particle_step", {{"min", bmin}, {"median", bmed}}},
          {"ns_per_particle_step_with_observers", {{"min", omin}, {"median", omed}}},
          {"observer_overhead", omin / bmin - 1},
          {"us_per_step", bmin * n / 1000},
          {"s_per_simulated_cycle", bmin * n * spc * 1e-9},
          {"contacts_per_particle_step", contacts},
          {"neighbour_rebuilds_per_repeat", static_cast<double>(rebuilds) / bare.size()},
          {"host", host_info()},
          {"memory_bytes_per_particle", bed.memory_bytes_per_particle()},
          {"build", SHAKER_BUILD_FLAGS},
          {"version", git_describe()}};
}

std::string format_bench_figures(const nlohmann::json& out, const std::string& backend, int n, long spc, int cycles,
                                 int repeats, int threads) {
  const double bmin = out["ns_per_particle_step"]["min"], bmed = out["ns_per_particle_step"]["median"];
  const double omin = out["ns_per_particle_step_with_observers"]["min"];
  const double omed = out["ns_per_particle_step_with_observers"]["median"];
  std::string text;
  char line[512];
  std::snprintf(line, sizeof line, "shaker bench: %s backend, %d particles, %ld steps/cycle, %d cycles x %d repeats, %d thread(s)\n",
                backend.c_str(), n, spc, cycles, repeats, threads);
  text += line;
  std::snprintf(line, sizeof line, "  ns per particle-step      min %.2f  median %.2f   (%.1f us/step, %.3f s per simulated cycle)\n",
                bmin, bmed, bmin * n / 1000, bmin * n * spc * 1e-9);
  text += line;
  std::snprintf(line, sizeof line, "  with the spec's observers min %.2f  median %.2f   (overhead %+.1f %%)\n", omin, omed,
                100 * (omin / bmin - 1));
  text += line;
  std::snprintf(line, sizeof line, "  contacts per particle-step %.4f, neighbour rebuilds per repeat %.1f (means over the repeats)\n",
                out["contacts_per_particle_step"].get<double>(), out["neighbour_rebuilds_per_repeat"].get<double>());
  text += line;
  if (out["memory_bytes_per_particle"].get<double>() > 0) {
    std::snprintf(line, sizeof line, "  memory %.0f bytes per particle\n", out["memory_bytes_per_particle"].get<double>());
    text += line;
  }
  std::snprintf(line, sizeof line, "  load average %s, build: %s\n",
                out["host"].value("load_average", nlohmann::json::array()).dump().c_str(), SHAKER_BUILD_FLAGS);
  text += line;
  return text;
}

}  // namespace shaker
