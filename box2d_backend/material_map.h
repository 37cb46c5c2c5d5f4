#pragma once
// Per-pair materials (friction, restitution) mapped onto Box2D's per-fixture values.
//
// Box2D gives every contact friction = sqrt(f_A f_B) and restitution = max(e_A, e_B) of its two
// fixtures (b2_contact.h). Particle fixtures carry the particle-particle values, so a
// particle-particle contact gets them exactly (sqrt(f*f) == f in IEEE float). The wall fixtures get
// the value that makes the mixing rule give the particle-wall pair value exactly, where one exists;
// where none does (wall restitution below the particles', wall friction > 0 with frictionless
// particles, or no float that mixes exactly), the particle-wall contacts are overridden per contact
// in b2ContactListener::PreSolve. The override is installed only when it is needed.

#include <box2d/b2_contact.h>
#include <nlohmann/json.hpp>

namespace shaker::box2d {

/// Friction and restitution of one pair type, as Box2D stores them (float).
struct PairValues {
  float mu = 0;
  float e = 0;
};

struct FixtureMaterial {
  float friction = 0;
  float restitution = 0;
};

struct MaterialMap {
  PairValues pp, pw;            ///< the values each pair type must get
  FixtureMaterial particle;     ///< on every particle fixture
  FixtureMaterial wall;         ///< on every container fixture
  bool friction_override = false;     ///< particle-wall friction set per contact in PreSolve
  bool restitution_override = false;  ///< particle-wall restitution set per contact in PreSolve
  bool needs_override() const { return friction_override || restitution_override; }

  /// What Box2D's mixing rule gives a particle-wall contact from the fixture values alone.
  PairValues mixed_pw() const;
  /// Sets the particle-wall pair values on one contact (call only for particle-wall contacts).
  void override_pw(b2Contact& c) const;
  nlohmann::json to_json() const;
};

/// Fixture values for the pair values (mu >= 0, e in [0, 1]); `has_walls` = false leaves the wall
/// fixture values at the particle values and never asks for an override.
MaterialMap map_materials(double mu_pp, double e_pp, double mu_pw, double e_pw, bool has_walls);

}  // namespace shaker::box2d
