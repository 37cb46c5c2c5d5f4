// The stability_audit oracle against configurations whose answers are known by construction:
// an overlap of a given depth, a particle through a wall, a bed at rest at known heights.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "observe/stability_audit.h"

namespace shaker {
namespace {

struct AuditFixture {
  Scene scene;
  RunContext ctx;
  ParticleState s;
  AuditFixture() {
    scene.container.width = 0.01;
    scene.container.wall_height = 0.02;
    ctx.scene = &scene;
    ctx.width = 0.01;
    ctx.d_mean = 1e-3;
    ctx.gravity = 9.81;
    ctx.omega = 2 * std::numbers::pi * 20;
    ctx.amplitude = 1e-3;
    ctx.measure_cycles = 2;
    ctx.settled_height = 2e-3;
  }
  void add(double x, double y, double d = 1e-3, double vx = 0, double vy = 0) {
    s.x.push_back(x), s.y.push_back(y), s.vx.push_back(vx), s.vy.push_back(vy), s.omega.push_back(0), s.d.push_back(d);
    s.m.push_back(2500 * std::numbers::pi * d * d * d / 6);
  }
  nlohmann::json audit(StabilityAudit& a, long frames = 1) {
    for (double m : s.m) ctx.bed_mass += m;
    a.begin(ctx);
    for (long k = 0; k < frames; ++k) {
      Frame f;
      f.cycle = 0, f.state = &s;
      a.on_frame(f);
    }
    return a.finish();
  }
};

TEST(StabilityAudit, MeasuresAPairOverlapOfKnownDepth) {
  AuditFixture t;
  t.add(0.003, 0.0005);
  t.add(0.0038, 0.0005);  // centres 0.8 d apart: overlap 0.2 d
  t.add(0.007, 0.0005);   // alone
  StabilityAudit a;
  auto j = t.audit(a);
  EXPECT_NEAR(j["max_overlap_fraction"].get<double>(), 0.2, 1e-12);
  EXPECT_EQ(j["worst_overlap"]["particle"], 0);
  EXPECT_EQ(j["worst_overlap"]["partner"], 1);
  EXPECT_EQ(a.status(), "suspect");
}

TEST(StabilityAudit, SortAndSweepFindsOverlapsBetweenUnequalSizesInAnyOrder) {
  AuditFixture t;
  t.add(0.0050, 0.0030, 2e-3);   // large
  t.add(0.0059, 0.0030, 0.2e-3); // small: centres 0.9 mm apart, reach 1.1 mm, overlap 0.2 mm = 1 small diameter
  StabilityAudit a;
  auto j = t.audit(a);
  EXPECT_NEAR(j["max_overlap_fraction"].get<double>(), 1.0, 1e-9);
}

TEST(StabilityAudit, SeparatedBedOnTheFloorPasses) {
  AuditFixture t;
  for (int i = 0; i < 10; ++i) t.add(0.0005 + i * 0.001, 0.0005);  // touching the floor and each other exactly
  StabilityAudit a;
  auto j = t.audit(a);
  EXPECT_LE(j["max_overlap_fraction"].get<double>(), 1e-12);
  EXPECT_EQ(j["escapes"], 0);
  EXPECT_EQ(a.status(), "ok");
}

TEST(StabilityAudit, CountsAParticleThroughASideWallButNotOneAboveTheWalls) {
  AuditFixture t;
  t.add(-0.0002, 0.005);  // centre beyond the left face, below the top: escaped
  t.add(-0.003, 0.030);   // outside, above the 20 mm walls: flew over, not through
  StabilityAudit a;
  auto j = t.audit(a);
  EXPECT_EQ(j["escapes"], 1);
  EXPECT_NEAR(j["worst_escape_over_d"]["value"].get<double>(), 0.2, 1e-12);
  EXPECT_EQ(a.status(), "suspect");
}

TEST(StabilityAudit, EnergyRatioOfABedAtRestIsItsPotentialEnergyOverTheScale) {
  AuditFixture t;
  t.add(0.002, 0.0005);
  t.add(0.006, 0.0015);
  StabilityAudit a;
  auto j = t.audit(a);
  const double M = t.ctx.bed_mass, g = 9.81, aw = t.ctx.amplitude * t.ctx.omega;
  const double com = (t.s.m[0] * 0.0005 + t.s.m[1] * 0.0015) / M;
  const double expected = M * g * com / (0.5 * M * aw * aw + M * g * t.ctx.settled_height);
  EXPECT_NEAR(j["max_energy_ratio"].get<double>(), expected, 1e-12 * expected);
  EXPECT_NEAR(j["com_over_d"]["mean"].get<double>(), com / 1e-3, 1e-9);
}

TEST(StabilityAudit, AnExplodedBedExceedsTheEnergyLimit) {
  AuditFixture t;
  t.add(0.005, 0.001, 1e-3, 0, 100);  // 100 m/s: 1/2 v^2 = 5000 J/kg against ~0.1 J/kg
  StabilityAudit a;
  auto j = t.audit(a);
  EXPECT_GT(j["max_energy_ratio"].get<double>(), StabilityAudit::kMaxEnergyRatio);
  EXPECT_EQ(a.status(), "suspect");
}

TEST(StabilityAudit, FlagsANonFiniteFrame) {
  AuditFixture t;
  t.add(0.005, NAN);
  StabilityAudit a;
  auto j = t.audit(a);
  EXPECT_EQ(j["non_finite_frames"], 1);
  EXPECT_EQ(a.status(), "suspect");
}

}  // namespace
}  // namespace shaker
