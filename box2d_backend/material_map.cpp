#include "box2d_backend/material_map.h"

#include <cmath>
#include <optional>

namespace shaker::box2d {

namespace {

/// A wall fixture friction f_w with sqrt(f_p f_w) == mu_pw exactly in float, if one exists near
/// mu_pw^2 / f_p (rounding can leave the first guess one ulp off, so a few neighbours are tried).
std::optional<float> exact_wall_friction(float f_p, float mu_pw) {
  if (mu_pw == 0) return 0.0f;
  if (f_p == 0) return std::nullopt;  // sqrt(0 * f_w) = 0 for every f_w
  float guess = static_cast<float>(static_cast<double>(mu_pw) * mu_pw / f_p);
  float up = guess, down = guess;
  for (int i = 0; i < 16; ++i) {
    if (b2MixFriction(f_p, up) == mu_pw) return up;
    if (b2MixFriction(f_p, down) == mu_pw) return down;
    up = std::nextafter(up, INFINITY);
    down = std::nextafter(down, 0.0f);
  }
  return std::nullopt;
}

}  // namespace

MaterialMap map_materials(double mu_pp, double e_pp, double mu_pw, double e_pw, bool has_walls) {
  MaterialMap m;
  m.pp = {static_cast<float>(mu_pp), static_cast<float>(e_pp)};
  m.pw = {static_cast<float>(mu_pw), static_cast<float>(e_pw)};
  m.particle = {m.pp.mu, m.pp.e};
  if (!has_walls) {
    m.wall = m.particle;
    return m;
  }
  if (auto f = exact_wall_friction(m.particle.friction, m.pw.mu)) {
    m.wall.friction = *f;
  } else {
    m.wall.friction = m.pw.mu;
    m.friction_override = true;
  }
  // max(e_p, e_w) == e_pw only when the wall value is the larger one.
  m.wall.restitution = m.pw.e;
  m.restitution_override = b2MixRestitution(m.particle.restitution, m.wall.restitution) != m.pw.e;
  return m;
}

PairValues MaterialMap::mixed_pw() const {
  return {b2MixFriction(particle.friction, wall.friction), b2MixRestitution(particle.restitution, wall.restitution)};
}

void MaterialMap::override_pw(b2Contact& c) const {
  c.SetFriction(pw.mu);
  c.SetRestitution(pw.e);
}

nlohmann::json MaterialMap::to_json() const {
  PairValues mixed = mixed_pw();
  return {{"particle_particle", {{"mu", pp.mu}, {"restitution", pp.e}}},
          {"particle_wall", {{"mu", pw.mu}, {"restitution", pw.e}}},
          {"fixture_values",
           {{"particle", {{"friction", particle.friction}, {"restitution", particle.restitution}}},
            {"wall", {{"friction", wall.friction}, {"restitution", wall.restitution}}}}},
          {"mixing_rule", "friction sqrt(f_A f_B), restitution max(e_A, e_B), threshold min(t_A, t_B)"},
          {"particle_wall_by_mixing", {{"mu", mixed.mu}, {"restitution", mixed.e}}},
          {"presolve_override",
           {{"friction", friction_override},
            {"restitution", restitution_override},
            {"why", !needs_override() ? "not needed: mixing gives both pair values exactly"
                                      : "mixing cannot give the particle-wall value; set per contact in PreSolve"}}}};
}

}  // namespace shaker::box2d
