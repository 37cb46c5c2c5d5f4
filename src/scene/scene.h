#pragma once
// The common scene: pure data, SI units throughout (m, kg, s, N, rad).
// Both backends are created from a resolved Scene; nothing else crosses the interface.
// Defaults live here, in the member initialisers, and nowhere else.

#include <cstdint>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/reference_configuration.h"

namespace shaker {

/// How mass and moment of inertia follow from the diameter.
/// Mass is always that of a solid sphere, m = rho*pi*d^3/6 (the paper's choice);
/// the option changes only the moment of inertia.
enum class Inertia {
  SolidSphere,  ///< I = m d^2 / 10 (the paper)
  Disc,         ///< I = m d^2 / 8  (a uniform disc of the same mass)
};

/// One explicitly placed particle (verification scenes). Position in the container frame.
struct ParticleInit {
  double x = 0, y = 0;        ///< centre (m)
  double d = 1e-3;            ///< diameter (m)
  double vx = 0, vy = 0;      ///< velocity (m/s)
  double omega = 0;           ///< angular velocity (rad/s), counter-clockwise positive
};

struct ParticleSpec {
  int count = 0;                    ///< number of particles (generated packing)
  double bed_depth_over_d = 0;      ///< alternative to count: N = (H/d)(W/d), as in Table 1
  double d_min = 0.9e-3;            ///< smallest diameter (m), uniform distribution
  double d_max = 1.1e-3;            ///< largest diameter (m)
  double density = 2500;            ///< kg/m^3
  Inertia inertia = Inertia::SolidSphere;
  /// A generated bed's initial lattice: loose square rows of pitch 1.05 d_max with a seeded jitter
  /// (settled from there), or touching discs of one diameter on a triangular lattice (the densest
  /// packing of discs, for beds with few defects).
  enum class Packing { LooseSquare, Triangular } packing = Packing::LooseSquare;
  std::vector<ParticleInit> list;   ///< explicit particles; when non-empty, count = list.size()
  std::string from_state;           ///< the state file the list came from ("" = none)
  /// A bed from a state file keeps the mean diameter of the scene that made it (the skin, the
  /// grids and every "/ d" of the observers are as they were), not its sample's mean.
  double nominal_d_mean = 0;
  double d_mean() const;            ///< mean diameter (m): (d_min+d_max)/2, or the list's mean (or nominal_d_mean)
};

/// The container: a floor at y = 0 and side walls through the floor's ends (x = 0 and x = width),
/// all moving together vertically as y_c(t). Walls are rigid planes. A side wall may lean by an
/// angle from the vertical, positive outward (the container wider at the top); the floor keeps its
/// width (backend/side_wall_frame.h has the walls' normals and the width at a height).
struct ContainerSpec {
  bool present = true;
  double width = 0.05;          ///< inner width W of the floor (m)
  double wall_height = 0.1;     ///< vertical height of the side walls' top above the floor (m)
  bool floor = true, left = true, right = true;
  double tilt_left = 0, tilt_right = 0;  ///< rad from the vertical, positive outward
  bool tilted() const { return tilt_left != 0 || tilt_right != 0; }
};

/// Vertical container motion y_c = a sin(2 pi f tau), tau counted from the end of settling.
/// The amplitude ramps from 0 to a over ramp_cycles so that the velocity starts continuous.
struct VibrationSpec {
  double frequency = 0;     ///< f (Hz); 0 = static container
  double amplitude = 0;     ///< a (m)
  double ramp_cycles = 1;   ///< cycles of linear amplitude ramp at the start of shaking
  bool active() const { return frequency > 0 && amplitude > 0; }
  double gamma(double g) const;   ///< Gamma = a (2 pi f)^2 / g
};

/// Contact parameters of one pair type (particle-particle or particle-wall).
struct MaterialPair {
  double k_n = 0;           ///< normal stiffness (N/m)
  double nu_n = 0;          ///< normal dashpot coefficient (N s/m), constant (not mass-scaled)
  std::optional<double> restitution;  ///< when given instead of nu_n: nu_n derived for the mean pair
  double k_t = 0;           ///< tangential stiffness (N/m)
  double mu = 0;            ///< Coulomb friction coefficient
};

/// A window of the container's phase φ (degrees, y_c = a sin φ); from > to wraps through 360.
struct PhaseWindow {
  double from_deg = 0, to_deg = 360;
  bool contains(double deg) const { return from_deg <= to_deg ? deg >= from_deg && deg < to_deg : deg >= from_deg || deg < to_deg; }
};

struct Materials {
  MaterialPair pp;  ///< particle-particle
  MaterialPair pw;  ///< particle-wall
  /// Side-wall friction only in these windows of the container's phase (the floor keeps pw.mu; the
  /// side walls have mu = 0 outside them); empty = always. Applies once shaking has started.
  std::vector<PhaseWindow> side_friction_phase;
};

/// Time step: given in seconds or as a fraction of the mean-pair contact time, then snapped
/// so that a vibration cycle is a whole number of steps.
struct TimeStepSpec {
  std::optional<double> dt;                  ///< requested dt (s)
  std::optional<double> fraction_of_contact; ///< requested dt / t_c
};

/// Settling: the container is held still until the kinetic energy per particle falls below
/// ke_per_particle_over_mgd * (m g d) of the mean particle (checked every check_interval_s),
/// or max_time elapses (then the run is flagged "unsettled" in the result, not refused).
struct SettleSpec {
  double min_time = 0.05;            ///< s
  double max_time = 1.0;             ///< s
  double ke_per_particle_over_mgd = 1e-3;
  double check_interval = 0.01;      ///< s
};

/// One interval a stopping rule waits for: the 95 % interval of the result value at `path`
/// (dotted, e.g. "observables.wall_shear.net_tangential_N"; the interval is the sibling
/// ci95.<leaf>) has a half-width <= rel |value| (rel > 0) or <= abs (abs > 0).
struct StopCriterion {
  std::string path;
  double rel = 0, abs = 0;
};

/// run.until: measure_cycles, then `growth` times as many, ... up to max_cycles, until every
/// criterion holds. Each round is a complete run from the same seed, so the final record is exactly
/// the run of its cycle count; the record says why it stopped.
struct StopRule {
  std::vector<StopCriterion> criteria;
  int max_cycles = 0;
  int growth = 2;  ///< cycles of a round over those of the round before
  bool active() const { return !criteria.empty(); }
};

struct RunLength {
  StopRule until;
  SettleSpec settle;
  bool settle_enabled = true;
  int warmup_cycles = 5;
  int measure_cycles = 200;
  double duration = 0;   ///< s; for scenes without vibration (then cycles are unused)
};

/// How the native backend cuts the rows into the threads' blocks. The bits never depend on it.
enum class ThreadSplit {
  Measured,   ///< list entries in proportion to each thread's measured speed (re-cut when 3 % off)
  Even,       ///< equal list entries per thread, re-cut at each list rebuild only
  Scrambled,  ///< a different uneven cut every 64 steps: a check that the bits do not depend on it
};

inline const char* to_string(ThreadSplit s) {
  return s == ThreadSplit::Even ? "even" : s == ThreadSplit::Scrambled ? "scrambled" : "measured";
}

/// Settings only the native backend has.
struct NativeSettings {
  bool clamp_normal = false;      ///< no tensile normal force (F_n >= 0)
  bool coulomb_cap_abs_normal = false;  ///< Coulomb cap mu |F_n| on a tensile tail (default mu max(F_n, 0))
  double skin_over_d = 0.2;       ///< Verlet skin as a fraction of the mean diameter
  double max_overlap_fraction = 0.1;  ///< runtime guard: overlap / min(d) above this stops the run
  double ke_blowup_factor = 100;  ///< runtime guard: KE above this times the energy scale stops the run
  int guard_interval = 64;        ///< steps between runtime guard checks
  int sort_interval = 16;         ///< neighbour-list rebuilds between spatial re-sorts of the arrays (0: never)
  ThreadSplit thread_split = ThreadSplit::Measured;  ///< on several threads
};

/// Settings only the Box2D backend has.
struct Box2DSettings {
  int steps_per_cycle = 2000;
  int velocity_iterations = 8;
  int position_iterations = 3;
  std::optional<double> restitution_threshold;  ///< m/s; default from g dt / (1 - e)
  double length_unit = 1e-3;      ///< metres per Box2D length unit
  double static_dt = 2.5e-5;      ///< step (s) for scenes without vibration
  double wall_thickness_over_d = 5;
  double max_overlap_fraction = 0.1;  ///< runtime guard: contact penetration / smaller diameter above this stops the run
  int overlap_check_interval = 4;     ///< steps between scans of the contact penetrations (docs/stability.md: cost)
};

/// Particle frames for ParaView and OVITO (observable "frames", docs/frames.md): `per_cycle` frames
/// at evenly spaced phases of each measured cycle in [first_cycle, last_cycle], and one at the end
/// of the last measured cycle when the range reaches it.
struct FrameSpec {
  int per_cycle = 8;
  long first_cycle = 0;
  long last_cycle = -1;  ///< inclusive; -1: the last measured cycle
  bool vtp = true;       ///< VTK XML PolyData, one .vtp per frame and a .pvd time series
  bool lammps = false;   ///< a LAMMPS text dump (frames.lammpstrj)
};

struct SavedState;

struct Scene {
  std::string description;
  ParticleSpec particles;
  ContainerSpec container;
  VibrationSpec vibration;
  Materials materials;
  std::string contact_model = kReferenceContactModel;
  TimeStepSpec time_step;
  RunLength run;
  std::vector<std::string> observables;
  FrameSpec frames;                ///< used when observables has "frames"
  double gravity = 9.81;           ///< m/s^2, acting in -y
  std::uint64_t seed = 1;
  std::string backend = kReferenceBackend;
  NativeSettings native;
  Box2DSettings box2d;
  bool allow_unstable = false;     ///< from the CLI (--allow-unstable), not from JSON
  /// particles.from_state: the saved state (its particles are in particles.list; the backend's
  /// section restores the rest when the dynamics match).
  std::shared_ptr<const SavedState> restart;

  nlohmann::json source;           ///< the spec as written (after --set overrides)
  std::vector<std::string> leaves; ///< JSON pointers of every leaf in `source`

  bool wants(const std::string& observable) const;
};

}  // namespace shaker
