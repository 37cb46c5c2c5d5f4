#pragma once
// The small interface both backends implement. A backend is created from a resolved Scene, advances
// one step at a time, and reports state and wall loads in SI. It records wall loads only while an
// observer asked for them (record_wall_loads(true)), so a scene pays only for what it requests.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/particle_state.h"
#include "backend/wall_loads.h"
#include "scene/scene.h"

namespace shaker {

/// A numerical failure detected at run time (exit status 3, result status "unstable").
struct NumericalFailure {
  std::string kind;   ///< "nan", "overlap", "energy", "escape"
  long step = 0;
  int particle = -1;
  double value = 0;   ///< the offending overlap fraction, energy ratio, ...
  std::string message;
  nlohmann::json to_json() const {
    return {{"kind", kind}, {"step", step}, {"particle", particle}, {"value", value}, {"message", message}};
  }
};

/// How a backend took a saved state (restore_state).
struct RestoreOutcome {
  bool exact = false;  ///< it continues with the bits of the run that saved the state
  std::string note;    ///< what was and was not restored, when not exact
};

class Backend {
 public:
  virtual ~Backend() = default;

  virtual std::string name() const = 0;
  /// The time step (s). For a vibrated scene a cycle is a whole number of steps.
  virtual double dt() const = 0;
  virtual double time() const = 0;
  virtual long steps_taken() const = 0;
  /// From now on the container follows the vibration (ramped from the current time).
  virtual void start_vibration() = 0;
  /// Advances one step. Check failure() afterwards.
  virtual void step() = 0;
  /// Advances `steps` steps, or fewer when one fails, calling `after_step` (when given) after each
  /// with that step's time(), container(), wall_loads() and contact_count() readable. Not the
  /// particles: a backend may already have begun the next step's particle update (the native one
  /// on several threads fuses it into the force pass), so read_state() waits for the return.
  /// The same numbers as calling step() `steps` times. Returns the steps taken (fewer than asked
  /// only after a failure).
  virtual long advance(long steps, const std::function<void()>& after_step = {}) {
    long k = 0;
    for (; k < steps && !failure(); ++k) {
      step();
      if (after_step) after_step();
    }
    return k;
  }
  virtual const NumericalFailure* failure() const = 0;

  virtual void read_state(ParticleState& out) const = 0;
  virtual ContainerState container() const = 0;
  virtual void record_wall_loads(bool on) = 0;
  /// From now on read_state() fills ParticleState::wall_tangential (frames ask for it). False when
  /// the backend cannot tell.
  virtual bool report_wall_tangential(bool /*on*/) { return false; }
  /// Loads of the last step; all zero unless record_wall_loads(true).
  virtual const WallLoads& wall_loads() const = 0;

  /// What actually ran: force kernels, bookkeeping, effective settings (JSON for result.json).
  virtual nlohmann::json active() const = 0;
  /// Contacts currently active (for benchmarks: contacts per particle-step).
  virtual long contact_count() const = 0;
  /// Neighbour-list rebuilds so far (0 where the backend has none of its own).
  virtual long neighbour_rebuilds() const { return 0; }

  /// The dynamic state the next step needs beyond the scene (restart files): saved between steps,
  /// never from advance()'s after_step. It carries a key of the dynamics it belongs to.
  virtual nlohmann::json save_state() const = 0;
  /// Restores a state this backend saved into a backend made from the scene (whose particles are
  /// already the state's). Restores what the key allows; the outcome says whether the continued run
  /// has the same bits as the one that saved it.
  virtual RestoreOutcome restore_state(const nlohmann::json& saved) = 0;
};

/// Which accuracy knob of its backend a run's spec sets, and to what (the work-precision study).
/// A run on the backend's step ladder (time step or steps per cycle only) has `ladder` set and a
/// `fineness` that grows as the step shrinks; the others are knob points off the ladder.
struct AccuracySetting {
  std::string knob, value;   ///< e.g. "dt", "t_c/10"; "steps per cycle", "2000"
  std::string short_label;   ///< plot label ("it 4/2")
  bool ladder = false;
  double fineness = 0;       ///< ladder order: larger is finer
  double fraction = 0;       ///< dt / t_c where the spec sets it (0: not set)
};

/// One row of the backend table: how to create the backend and everything a caller would otherwise
/// decide by comparing its name.
struct BackendEntry {
  std::string name;
  std::string display_name;  ///< in tables and figures ("native", "Box2D")
  std::string description;
  /// Rigid bodies with impulse contacts (no overlap, no contact duration), as opposed to soft spheres.
  bool rigid = false;
  /// A run continued from this backend's saved state has the same bits as the uninterrupted run
  /// (restore_state is exact for the same scene); the settle cache is used only then.
  bool exact_restart = false;
  /// The Table 1 bed's cost on the reference machine, one thread (docs/performance.md): ns per
  /// particle-step and resident bytes per particle; validate's estimates scale them.
  double reference_ns_per_particle_step = 0;
  double reference_bytes_per_particle = 0;
  std::unique_ptr<Backend> (*create)(const Scene&, int threads);
  /// Effective settings and derived values this backend would use (printed by validate).
  nlohmann::json (*describe)(const Scene&);
  /// JSON pointers of the spec's leaves this backend does not use (reported, never dropped silently).
  std::vector<std::string> (*ignored_fields)(const Scene&);
  /// JSON pointers of the spec's leaves this backend uses; with ignored_fields a partition of the leaves.
  std::vector<std::string> (*used_fields)(const Scene&);
  /// Everything checkable before a run (the time-step bound, derived settings); throws SpecError.
  void (*check_scene)(const Scene&);
  /// Sets the spec's time step to `fraction` of a contact time `t_c` (s): the backend's own
  /// time-step knob (the native one derives t_c from the spec's materials itself).
  void (*set_time_step_fraction)(nlohmann::json& spec, double fraction, double t_c);
  /// The same scene at half the step of a run that used `dt` (s) and `steps_per_cycle`.
  nlohmann::json (*half_step)(const nlohmann::json& spec, double dt, long steps_per_cycle);
  /// The accuracy setting a run's source spec makes (`contact_model`, `steps_per_cycle`: the run's).
  AccuracySetting (*accuracy_setting)(const nlohmann::json& source_spec, const std::string& contact_model,
                                      double steps_per_cycle);
};

}  // namespace shaker
