// The observer table: names, fixed order, what each needs from the runner.

#include <gtest/gtest.h>

#include "observe/observer.h"

namespace shaker {
namespace {

TEST(ObserveTable, CreatesTheNamedObserversInTheFixedOrder) {
  Scene s;
  s.observables = {"momentum_closure", "convection", "wall_shear", "bed_state", "displacement_field", "wall_contacts"};
  const auto obs = make_observers(s);
  ASSERT_EQ(obs.size(), 6u);
  const char* order[] = {"displacement_field", "convection", "wall_shear", "wall_contacts", "bed_state",
                         "momentum_closure"};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(obs[i]->name(), order[i]);
  // What the runner must provide.
  EXPECT_FALSE(obs[0]->needs_wall_loads());
  EXPECT_FALSE(obs[1]->needs_wall_loads());
  for (int i = 2; i < 6; ++i) EXPECT_TRUE(obs[i]->needs_wall_loads()) << obs[i]->name();
  EXPECT_EQ(obs[0]->frames_per_cycle(), 1);
  EXPECT_EQ(obs[1]->frames_per_cycle(), 1);
  EXPECT_EQ(obs[2]->frames_per_cycle(), 1);
  EXPECT_EQ(obs[3]->frames_per_cycle(), 1);
  EXPECT_EQ(obs[4]->frames_per_cycle(), 72);
  EXPECT_EQ(obs[5]->frames_per_cycle(), 1);
}

TEST(ObserveTable, OnlyTheNamedOnes) {
  Scene s;
  EXPECT_TRUE(make_observers(s).empty());
  s.observables = {"wall_shear"};
  const auto obs = make_observers(s);
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0]->name(), "wall_shear");
}

TEST(ObserveTable, EveryObserverCopesWithAStaticScene) {
  // A scene without vibration: steps_per_cycle = 0, no cycles, no steps, no frames.
  Scene s;
  s.observables = {"displacement_field", "convection", "wall_shear", "wall_contacts", "bed_state", "momentum_closure",
                   "surface_profile"};
  RunContext ctx;
  ctx.scene = &s;
  ctx.dt = 1e-5;
  ctx.particles = 10;
  ctx.d_mean = 1e-3;
  ctx.width = 0.05;
  ctx.bed_mass = 1e-5;
  ctx.gravity = 9.81;
  for (const auto& o : make_observers(s)) {
    o->begin(ctx);
    const nlohmann::json j = o->finish();
    EXPECT_FALSE(j["applicable"].get<bool>()) << o->name();
    EXPECT_EQ(o->status(), "ok") << o->name();
    EXPECT_TRUE(o->files().empty()) << o->name();
  }
}

}  // namespace
}  // namespace shaker
