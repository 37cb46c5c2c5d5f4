#pragma once
// Observers measure the paper's quantities from what a backend reports, never inside its force
// loop. The runner attaches only the observers the spec names; each says what it needs.
// All observers are backend-independent: they see SI state and wall loads only.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/particle_state.h"
#include "backend/wall_loads.h"
#include "scene/scene.h"
#include "util/state_archive.h"

namespace shaker {

/// Facts about the run an observer may need, fixed before measuring starts.
struct RunContext {
  const Scene* scene = nullptr;
  double dt = 0;                ///< s
  long steps_per_cycle = 0;     ///< 0 for a static scene
  double period = 0;            ///< s (0 for a static scene)
  double omega = 0;             ///< rad/s
  double amplitude = 0;         ///< m
  int particles = 0;
  double d_mean = 0;            ///< m
  double width = 0;             ///< container width W (m)
  double bed_mass = 0;          ///< total particle mass M (kg)
  double gravity = 0;           ///< m/s^2
  double mu_pw = 0;             ///< particle-wall friction coefficient of the resolved law
  double settled_height = 0;    ///< H: measured settled surface height above the floor (m)
  int measure_cycles = 0;
  std::filesystem::path out_dir;  ///< the run's output directory (observers that write as they go: frames)
  bool resuming = false;          ///< begin() is followed by persist() from a checkpoint: keep files written so far
};

/// One step of the measured part of the run (called after the step).
struct StepSample {
  long cycle = 0;               ///< measured cycle index, 0-based
  long step_in_cycle = 0;       ///< 1..steps_per_cycle (the step ending at this phase)
  double t = 0;                 ///< time at the end of the step (s)
  double phase = 0;             ///< oscillation phase at the end of the step, in [0, 2 pi)
  ContainerState container;
  const WallLoads* loads = nullptr;  ///< non-null only when the observer needs wall loads
};

/// A snapshot of particle state (when the observer asked for frames).
struct Frame {
  long cycle = 0;
  long step_in_cycle = 0;       ///< 0 = the stroboscopic phase 0 at the start of the cycle
  double t = 0;
  double phase = 0;             ///< [0, 2 pi)
  ContainerState container;
  const ParticleState* state = nullptr;
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual std::string name() const = 0;
  virtual bool needs_wall_loads() const { return false; }
  /// Frames carry each disc's tangential side-wall force (ParticleState::wall_tangential).
  virtual bool needs_wall_tangential() const { return false; }
  /// Frames wanted per cycle, at evenly spaced phases starting at phase 0 (0 = none). A frame at
  /// the start of measured cycle c has cycle = c, step_in_cycle = 0; one extra frame is delivered
  /// at the end of the last cycle (cycle = measure_cycles, step_in_cycle = 0).
  virtual int frames_per_cycle() const { return 0; }
  virtual void begin(const RunContext&) {}
  virtual void on_step(const StepSample&) {}
  virtual void on_frame(const Frame&) {}
  /// The observer's block under result.json "observables"/<name()>.
  virtual nlohmann::json finish() = 0;
  /// "ok", or "suspect" when a physical consistency check failed (with the numbers in finish()).
  virtual std::string status() const { return "ok"; }
  /// Its accumulators, saved into or restored from a checkpoint taken between two measured cycles
  /// (a restore follows begin()); every member that on_step or on_frame changes, so that a resumed
  /// run has the bits of the uninterrupted one.
  virtual void persist(StateArchive& a) = 0;
  /// Extra files (name -> CSV text) to write beside result.json.
  virtual std::vector<std::pair<std::string, std::string>> files() const { return {}; }
};

/// Creates the observers a scene names, in a fixed order. Unknown names never reach here
/// (the spec parser rejects them).
std::vector<std::unique_ptr<Observer>> make_observers(const Scene& scene);

}  // namespace shaker
