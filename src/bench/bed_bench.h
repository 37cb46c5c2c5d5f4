#pragma once
// One shaking bed set up for timing: settled for the spec's minimum time and warmed by the spec's
// warm-up cycles (at least two), then timed over whole cycles (side-wall contacts vary through the
// cycle, so partial cycles mislead), with or without the spec's observers. Every timed stretch
// starts from the warmed state (saved once, restored before each), so repeats, rounds, and the
// bare and observed timings all time the same cycles: the bed's own evolution (a shaken bed's
// cost per step drifts from cycle to cycle) does not enter a comparison. Shared by every form of
// `shaker bench`, so a single bench, a round of many and the work-precision table time the same
// thing.

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/backend.h"
#include "scene/scene.h"

namespace shaker {

/// One timed stretch of whole cycles.
struct CycleTiming {
  double ns_per_particle_step = 0, contacts_per_particle_step = 0;
  long steps = 0, rebuilds = 0;
};

class BedBench {
 public:
  /// Creates the backend (its time-step check runs here) and warms the bed up. Throws SpecError for
  /// a scene without vibration and NumericalError when a guard stops the backend.
  BedBench(const Scene& scene, const BackendEntry& entry, int threads);
  ~BedBench();
  BedBench(BedBench&&) noexcept;

  CycleTiming time_cycles(int cycles, bool with_observers);

  const std::string& backend_name() const { return backend_name_; }
  int particles() const { return particles_; }
  int threads() const { return threads_; }
  long steps_per_cycle() const { return steps_per_cycle_; }
  double dt() const;
  double memory_bytes_per_particle() const;

 private:
  void stop_if_failed() const;
  Scene scene_;
  std::string backend_name_;
  std::unique_ptr<Backend> backend_;
  int particles_ = 0, threads_ = 1;
  long steps_per_cycle_ = 0;
  nlohmann::json start_;  ///< the backend's state after the warm-up
};

/// The figures of `shaker bench --json` for paired bare and observed timings of one bed: min and
/// median ns per particle-step, the per-step and per-cycle costs of the fastest bare repeat, and the
/// contact and rebuild counts as means over the bare repeats.
nlohmann::json bench_figures(const BedBench& bed, const std::vector<CycleTiming>& bare,
                             const std::vector<CycleTiming>& observed, int cycles, const std::string& spec_file);

/// The single-configuration text: ns per particle-step (min, median), with observers, contacts,
/// rebuilds, memory and the load average (other tools parse its "ns per particle-step" line).
std::string format_bench_figures(const nlohmann::json& figures, const std::string& backend, int particles,
                                 long steps_per_cycle, int cycles, int repeats, int threads);

}  // namespace shaker
