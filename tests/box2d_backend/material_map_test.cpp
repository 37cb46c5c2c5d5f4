// Fixture values reproduce the pair values through Box2D's mixing rules, or the override is flagged.

#include <iostream>

#include <gtest/gtest.h>

#include "box2d_backend/material_map.h"
#include "scene/packing.h"

namespace shaker::box2d {
namespace {

TEST(Box2DMaterialMap, ParticlePairMixingIsExact) {
  // sqrt(f * f) == f in IEEE float (round to nearest): particle-particle contacts need no override.
  Rng rng(3);
  for (int i = 0; i < 200000; ++i) {
    const float f = static_cast<float>(rng.uniform(0, 10));
    ASSERT_EQ(b2MixFriction(f, f), f) << f;
  }
}

TEST(Box2DMaterialMap, WallFrictionIsFoundForMixing) {
  Rng rng(5);
  int overrides = 0;
  for (int i = 0; i < 20000; ++i) {
    const double mu_pp = rng.uniform(0.01, 2), mu_pw = rng.uniform(0, 2);
    MaterialMap m = map_materials(mu_pp, 0.8, mu_pw, 0.8, true);
    if (m.friction_override) {
      ++overrides;
      continue;
    }
    ASSERT_EQ(m.mixed_pw().mu, m.pw.mu) << mu_pp << " " << mu_pw;
  }
  // A float that mixes exactly nearly always exists; the override covers the rest.
  std::cout << "[measured] " << overrides << " of 20000 random (mu_pp, mu_pw) need the friction override\n";
  EXPECT_LT(overrides, 400);  // measured 191 (about 1 %): sqrt halves steps, products can skip floats
}

TEST(Box2DMaterialMap, OverrideOnlyWhereMixingCannotWork) {
  EXPECT_FALSE(map_materials(1.0, 0.8, 1.0, 0.8, true).needs_override());
  EXPECT_FALSE(map_materials(1.0, 0.8, 0.0, 0.8, true).needs_override());
  EXPECT_EQ(map_materials(1.0, 0.8, 0.0, 0.8, true).wall.friction, 0.0f);
  EXPECT_FALSE(map_materials(0.5, 0.5, 0.3, 0.98, true).restitution_override);
  EXPECT_TRUE(map_materials(0.5, 0.9, 0.3, 0.5, true).restitution_override);
  EXPECT_TRUE(map_materials(0.0, 0.8, 0.3, 0.8, true).friction_override);
  EXPECT_FALSE(map_materials(0.0, 0.9, 0.3, 0.5, false).needs_override());  // no walls, nothing to mix
}

}  // namespace
}  // namespace shaker::box2d
