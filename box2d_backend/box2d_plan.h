#pragma once
// Every setting the Box2D backend runs with, derived once from the scene: units, time step,
// iterations, per-pair materials, restitution threshold and container geometry. The backend reads
// only this; describe_box2d() and Backend::active() print it, so every choice is visible.

#include <string>

#include <nlohmann/json.hpp>

#include "box2d_backend/material_map.h"
#include "box2d_backend/unit_scale.h"
#include "scene/scene.h"

namespace shaker::box2d {

/// Restitution of one pair type and where it came from.
struct PairRestitution {
  double e = 0;
  std::string source;  ///< the spec field, or how it was derived from k_n, nu_n
  /// When derived: the linear law's e for the d_min and d_max pairs. A constant dashpot gives
  /// heavier pairs a higher e; Box2D has one e per pair type, so the spread is reported, not modelled.
  double e_d_min_pair = 0, e_d_max_pair = 0;
};

struct Box2DPlan {
  UnitScale units;

  // Time step. The harness's clock is n * dt (double, so a cycle is exactly steps_per_cycle steps);
  // Box2D integrates with h = float(dt), which differs from dt by < 6e-8 relative.
  double dt = 0;             ///< s
  float h = 0;               ///< s, handed to b2World::Step
  long steps_per_cycle = 0;  ///< 0 when the container does not vibrate
  std::string dt_source;
  int velocity_iterations = 8;
  int position_iterations = 3;

  double gravity = 9.81;     ///< m/s^2, in -y
  double mu_pp = 0, mu_pw = 0;
  PairRestitution e_pp, e_pw;
  bool has_walls = false;    ///< a container with at least one wall fixture
  MaterialMap materials;

  // Restitution threshold: impacts slower than this (relative normal speed after the step's
  // gravity) are perfectly inelastic. It must exceed the micro-bounce bound g h / (1 - e), or a
  // resting contact bounces forever at v* = e g h / (1 - e) (shared notes, section 2).
  double e_max = 0;                  ///< the largest restitution of the pair types in use
  double restitution_threshold = 0;  ///< m/s
  std::string threshold_source;
  double micro_bounce_bound = 0;     ///< m/s, g h / (1 - e_max); infinite for e_max = 1 with gravity
  bool threshold_below_bound = false;
  std::string threshold_warning;     ///< non-empty when resting contacts would not come to rest

  double wall_thickness = 0;  ///< m
  double wall_skin = 0;       ///< m: Box2D's polygon radius; the boxes are shrunk by it (see container_body.h)

  nlohmann::json to_json() const;
};

/// Factor on g h / (1 - e_max) of the default threshold: 1.5 leaves margin above the bound (shared
/// notes: at spc 2000, e = 0.8, 1.5 mm/s came to rest after 22 bounces, 1.0 mm/s bounced forever).
inline constexpr double kThresholdOverBound = 1.5;
/// Fallback for e_max = 1 (no finite bound: every Box2D bounce gains g h): 2 g h keeps a resting
/// contact (solver speed g h) at rest and leaves every impact faster than ~g h elastic.
inline constexpr double kThresholdOverGhForElastic = 2.0;

/// The largest Box2D step the stability map (docs/stability.md) found correct on the Table 1 bed:
/// 1000 steps per cycle at 20 Hz broke the Coulomb bound of the wall loads (flagged by the run), 500
/// changed the bed's kinetic energy at half the step, 200 overlapped by 15 % of a diameter, all exiting 0.
inline constexpr double kMaxBox2DDt = 25e-6;  // s

/// Refuses (SpecError naming the field) a step above kMaxBox2DDt unless the scene allows unstable steps.
void check_box2d_time_step(const Scene& s, double dt);

Box2DPlan plan_box2d(const Scene& scene);

/// The one contact model Box2D has.
inline constexpr const char* kBox2DContactModel = "box2d_rigid_impulse";
inline constexpr const char* kBox2DContactModelDescription =
    "rigid, impulse-based, Coulomb friction, restitution with threshold";

}  // namespace shaker::box2d
