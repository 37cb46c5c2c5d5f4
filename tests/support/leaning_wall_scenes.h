#pragma once
// Scenes with a leaning side wall for both backends' closed-form tests, and the closed forms.
//
// A disc on the left wall leaning outward by theta lies on an incline of phi = 90 deg - theta from
// the horizontal. With I = k m r^2 (solid sphere k = 2/5) and Coulomb friction mu it rolls without
// slipping while mu >= k / (1 + k) tan(phi), accelerating down the slope at g sin(phi) / (1 + k);
// on a steeper slope it slides at g (sin(phi) - mu cos(phi)). A disc resting in the V of two walls
// leaning outward by theta (no floor, no friction) takes mg / (2 sin theta) normal to each wall:
// in the lab frame |fx| = mg / (2 tan theta) and fy = mg / 2 at each wall.

#include <cmath>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "backend/backend.h"
#include "scene/side_wall_frame.h"

namespace shaker::test {

inline constexpr double kLeanD = 1e-3;      // disc diameter (m)
inline constexpr double kLeanRho = 2500;    // kg/m^3
inline constexpr double kLeanG = 9.81;      // m/s^2
inline constexpr double kSolidSphereK = 0.4;

inline double deg(double a) { return a * std::numbers::pi / 180; }
inline double lean_disc_mass() { return kLeanRho * std::numbers::pi / 6 * kLeanD * kLeanD * kLeanD; }

/// The incline's friction threshold between rolling and sliding: rolls while mu >= this.
inline double rolling_friction_threshold(double phi, double k = kSolidSphereK) { return k / (1 + k) * std::tan(phi); }

/// Acceleration down an incline phi (rad) from the horizontal, m/s^2.
inline double incline_acceleration(double phi, double mu, double k = kSolidSphereK) {
  if (mu >= rolling_friction_threshold(phi, k)) return kLeanG * std::sin(phi) / (1 + k);
  return kLeanG * (std::sin(phi) - mu * std::cos(phi));
}

/// Materials for both pair kinds: Table 1's stiffness, restitution e, friction mu (k_t = 2/7 k_n,
/// the stiffness ratio of an elastic sphere, so the tangential spring does not ring the roll).
inline nlohmann::json lean_materials(double e, double mu) {
  nlohmann::json m = {{"k_n", 10580}, {"restitution", e}, {"k_t", 10580.0 * 2 / 7}, {"mu", mu}};
  return {{"particle_particle", m}, {"particle_wall", m}};
}

/// One disc at rest touching the left wall, which leans outward by tilt_deg, `up_d` diameters up
/// the wall from its foot. No floor: the disc only meets the wall.
inline nlohmann::json disc_on_leaning_wall(double tilt_deg, double mu, const std::string& backend, double up_d = 30) {
  // The centre 1 nm beyond touching, so that rounding cannot put it inside the face.
  const double th = deg(tilt_deg), r = kLeanD / 2 + 1e-9, u = up_d * kLeanD;
  const double x = -u * std::sin(th) + r * std::cos(th), y = u * std::cos(th) + r * std::sin(th);
  return {{"backend", backend},
          {"gravity", kLeanG},
          {"particles", {{"list", nlohmann::json::array({{{"x", x}, {"y", y}, {"d", kLeanD}}})}, {"density", kLeanRho}}},
          {"container", {{"width", 10 * kLeanD}, {"wall_height", 100 * kLeanD}, {"walls", {"left"}}, {"wall_tilt_deg", {{"left", tilt_deg}}}}},
          {"materials", lean_materials(0.5, mu)},
          {"run", {{"duration", 0.1}}}};
}

/// Mean acceleration down the left wall (m/s^2) between t1 and t2 of a disc released at rest on it
/// (`b` built from `s`; NaN when the backend fails before t2).
inline double slope_acceleration(Backend& b, const Scene& s, double t1 = 0.01, double t2 = 0.05) {
  const SideWallFrame f = side_wall_frame(s.container, true);
  ParticleState st;
  auto v_up = [&] {
    b.read_state(st);
    return st.vx[0] * f.tx + st.vy[0] * f.ty;
  };
  const long n1 = std::lround(t1 / b.dt()), n2 = std::lround(t2 / b.dt());
  b.advance(n1);
  const double v1 = v_up(), ta = b.time();
  b.advance(n2 - n1);
  const double v2 = v_up(), tb = b.time();
  return b.failure() ? NAN : -(v2 - v1) / (tb - ta);
}

/// One disc dropped into the V of two frictionless walls leaning outward by tilt_deg whose feet
/// are half a diameter apart (no floor), a little above its resting height. At 45 deg it touches
/// each wall 0.1 d above the wall's foot.
inline nlohmann::json disc_in_v(double tilt_deg, const std::string& backend) {
  const double th = deg(tilt_deg), r = kLeanD / 2, W = 0.5 * kLeanD;
  const double y_touch = (r - 0.5 * W * std::cos(th)) / std::sin(th);
  return {{"backend", backend},
          {"gravity", kLeanG},
          {"particles", {{"list", nlohmann::json::array({{{"x", W / 2}, {"y", y_touch + 0.01 * kLeanD}, {"d", kLeanD}}})},
                         {"density", kLeanRho}}},
          {"container", {{"width", W}, {"wall_height", 100 * kLeanD}, {"walls", {"left", "right"}}, {"wall_tilt_deg", tilt_deg}}},
          {"materials", lean_materials(0.3, 0.0)},
          {"run", {{"duration", 0.3}}}};
}

}  // namespace shaker::test
