#pragma once
// The work-precision runs (ResultSet::work_precision) read as settings: which backend knob each run
// sets and to what (from its spec.source, never from directory names), its cost per simulated cycle,
// and each backend's reference (finest setting of the steps ladder) and noise-floor replicate (another
// seed at that setting). docs/work_precision.md, "Bed-level work-precision".

#include <string>
#include <vector>

#include "results/combined.h"
#include "results/result_set.h"

namespace shaker::report {

/// A run's part in the comparisons: on the reference configuration's backend (native), on a rigid
/// backend (Box2D), or on another backend (listed, not compared).
enum class WpRole { Reference, Rigid, Listed };

struct WpRun {
  const RunRecord* rec = nullptr;
  std::string backend;
  WpRole role = WpRole::Listed;
  std::string knob, value;   ///< e.g. "dt", "t_c/10"; "steps per cycle", "2000"; "iterations (velocity/position)", "4/2"
  std::string short_label;   ///< plot label of a knob point ("it 4/2")
  bool ladder = false;       ///< on the backend's steps ladder (dt fraction / steps per cycle only)
  double fineness = kNaN;    ///< ladder order, larger is finer (AccuracySetting::fineness)
  double fraction = kNaN;    ///< native: time_step.fraction_of_contact_time
  double steps_per_cycle = kNaN, dt_s = kNaN;
  double s_per_cycle = kNaN; ///< wall seconds per simulated cycle (the work axis)
  std::string time_source;   ///< "bench (load 2.1)" or "run wall time (loaded machine)"
  double load_average = kNaN;
  bool same_scene = true;    ///< false: another bed than the section's (not compared)
  std::string scene_diff;    ///< how its scene differs
};

struct WpBackend {
  std::vector<int> ladder;   ///< indices into WpSet::runs, coarse to fine (same scene)
  std::vector<int> knobs;    ///< settings off the ladder (same scene)
  int reference = -1;        ///< finest ladder setting, lowest seed
  int replicate = -1;        ///< another seed at the reference's setting: the noise floor
  bool is_ref_seed(const std::vector<WpRun>& runs, int i) const;
};

struct WpSet {
  std::vector<WpRun> runs;
  WpBackend reference;  ///< the reference configuration's backend (native)
  WpBackend rigid;      ///< the rigid backend of the table (Box2D)
  std::vector<std::string> notes;  ///< problems met reading times or scenes
};

/// The result refers to the records of `rs` (WpRun::rec): keep `rs` alive while it is used.
WpSet work_precision_runs(const ResultSet& rs);
WpSet work_precision_runs(const ResultSet&& rs) = delete;

/// Native default: dt = t_c/10 (Table 1); Box2D default: 2000 steps per cycle, 8/3 iterations.
inline constexpr double kNativeDefaultFraction = 0.1;
inline constexpr double kBox2dDefaultStepsPerCycle = 2000;

}  // namespace shaker::report
