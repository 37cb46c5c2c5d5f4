#pragma once
// The ONLY place where SI and Box2D units meet.
//
// Box2D 2.4.1's tolerances are compile-time constants in its own length unit (linear slop 0.005,
// polygon skin 0.01, AABB margin 0.1, max correction 0.2, max translation 2 per step), baked into
// libbox2d.so. Raw SI with 1 mm discs is broken (discs rest 5 d above walls, the AABB margin makes
// every pair a contact; shared notes box2d-facts.md section 1), so the scene is scaled instead:
//   length: 1 Box2D unit = length_m metres (box2d.length_unit, default 1 mm = the mean diameter),
//   time:   seconds (Box2D's only velocity constants are the restitution threshold, which we set
//           explicitly on every fixture, and the sleep tolerances, unused because sleeping is off),
//   mass:   1 Box2D unit = mass_kg (the mean particle's solid-sphere mass, so bodies have mass ~1;
//           Box2D has no mass-dependent thresholds, so this choice only keeps numbers near 1).
// Derived: velocity L/s, acceleration L/s^2, impulse M L/s, force M L/s^2, inertia M L^2.

#include <box2d/b2_math.h>

namespace shaker::box2d {

struct UnitScale {
  double length_m = 1e-3;  ///< metres per Box2D length unit
  double mass_kg = 1;      ///< kilograms per Box2D mass unit
  static constexpr double time_s = 1;  ///< seconds per Box2D time unit

  // SI -> Box2D (returned in double; the caller narrows to float at the Box2D call).
  double time(double seconds) const { return seconds / time_s; }
  double length(double metres) const { return metres / length_m; }
  double velocity(double m_per_s) const { return m_per_s * time_s / length_m; }
  double acceleration(double m_per_s2) const { return m_per_s2 * time_s * time_s / length_m; }
  double mass(double kg) const { return kg / mass_kg; }
  double angular_velocity(double rad_per_s) const { return rad_per_s * time_s; }
  double inertia(double kg_m2) const { return kg_m2 / (mass_kg * length_m * length_m); }
  b2Vec2 point(double x_m, double y_m) const {
    return b2Vec2(static_cast<float>(length(x_m)), static_cast<float>(length(y_m)));
  }
  b2Vec2 velocity(double vx, double vy) const {
    return b2Vec2(static_cast<float>(velocity(vx)), static_cast<float>(velocity(vy)));
  }

  // Box2D -> SI.
  double length_si(double units) const { return units * length_m; }
  double velocity_si(double units) const { return units * length_m / time_s; }
  double angular_velocity_si(double units) const { return units / time_s; }
  double impulse_si(double units) const { return units * mass_kg * length_m / time_s; }  ///< N s
  /// Mean force (N) of an impulse (Box2D units) delivered over a step of h Box2D time units.
  double force_si(double impulse_units, double h_units) const { return impulse_si(impulse_units) / (h_units * time_s); }
};

}  // namespace shaker::box2d
