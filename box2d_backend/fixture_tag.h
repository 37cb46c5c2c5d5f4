#pragma once
// What a fixture is, stored in its user data so that contact callbacks can tell particle-particle
// from particle-wall contacts and which wall, without a lookup.

#include <cstdint>
#include <optional>

#include <box2d/b2_fixture.h>

#include "backend/wall_loads.h"

namespace shaker::box2d {

enum class FixtureTag : std::uintptr_t {
  Particle = 0,  // the user-data default, so an untagged fixture is never mistaken for a wall
  Floor = 1,
  LeftWall = 2,
  RightWall = 3,
};

inline void tag_fixture(b2Fixture& f, FixtureTag t) { f.GetUserData().pointer = static_cast<std::uintptr_t>(t); }

inline FixtureTag tag_of(const b2Fixture& f) {
  // Box2D 2.4.1 has no const user-data accessor; reading it does not modify the fixture.
  return static_cast<FixtureTag>(const_cast<b2Fixture&>(f).GetUserData().pointer);
}

/// The wall a container fixture stands for; nullopt for a particle.
inline std::optional<Wall> wall_of(const b2Fixture& f) {
  switch (tag_of(f)) {
    case FixtureTag::Floor: return Wall::Floor;
    case FixtureTag::LeftWall: return Wall::Left;
    case FixtureTag::RightWall: return Wall::Right;
    case FixtureTag::Particle: break;
  }
  return std::nullopt;
}

}  // namespace shaker::box2d
