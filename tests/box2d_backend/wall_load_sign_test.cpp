// Sign conventions of the wall loads: force of each wall ON the particles, lab axes; the impulses
// add up to the particles' momentum change.

#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "box2d_scenes.h"

namespace shaker::test::b2d {
namespace {

struct ImpactRecord {
  double jx = 0, jy = 0;      // sum of wall force * dt over the run (N s), this wall
  double dpx = 0, dpy = 0;    // particle momentum change (kg m/s)
  int onsets = 0, max_contacts = 0;
  double m = 0;
};

ImpactRecord impact(json spec, Wall wall, long steps) {
  auto b = make_backend(spec);
  b->record_wall_loads(true);
  ParticleState s;
  b->read_state(s);
  ImpactRecord r;
  r.m = s.m[0];
  const double vx0 = s.vx[0], vy0 = s.vy[0];
  EXPECT_TRUE(run_steps(*b, steps, [&] {
    const WallLoad& w = b->wall_loads()[wall];
    r.jx += w.fx * b->dt(), r.jy += w.fy * b->dt();
    r.onsets += w.onsets;
    r.max_contacts = std::max(r.max_contacts, w.contacts);
  }));
  b->read_state(s);
  r.dpx = r.m * (s.vx[0] - vx0), r.dpy = r.m * (s.vy[0] - vy0);
  return r;
}

TEST(Box2DWallLoads, SideWallsPushTheParticleInward) {
  // No gravity: a disc hits the left wall at 0.1 m/s, another run the right wall.
  for (Wall wall : {Wall::Left, Wall::Right}) {
    const double sign = wall == Wall::Left ? -1 : 1;
    json spec = one_disc(wall == Wall::Left ? 0.6 * kD : 9.4 * kD, 5 * kD, sign * 0.1, 0, 0.8, 0.5, {"left", "right"});
    spec["gravity"] = 0;
    ImpactRecord r = impact(spec, wall, 400);
    std::cout << "[measured] " << (wall == Wall::Left ? "left" : "right") << " wall: J = (" << r.jx << ", " << r.jy
              << ") N s, dp = (" << r.dpx << ", " << r.dpy << "), m (1 + e) v = " << r.m * 1.8 * 0.1 << "\n";
    EXPECT_GT(-sign * r.jx, 0);  // left wall: fx > 0 on the particle; right wall: fx < 0
    EXPECT_NEAR(r.jx, r.dpx, 1e-6 * std::abs(r.dpx));  // the recorded impulse is what moved the disc
    EXPECT_NEAR(std::abs(r.jx), r.m * 1.8 * 0.1, 1e-3 * r.m * 0.18);
    EXPECT_EQ(r.jy, 0.0);
    EXPECT_EQ(r.onsets, 1);
    EXPECT_EQ(r.max_contacts, 1);
  }
}

TEST(Box2DWallLoads, FrictionOnAParticleSlidingDownAWallPointsUp) {
  // With gravity: a disc falling at 0.2 m/s hits the left wall at 0.05 m/s; it slides throughout
  // the impact (the impulse to stop slip, m v_t / 3.5, exceeds mu J_n), so J_t = mu J_n exactly.
  const double mu = 0.5, e = 0.8;
  json spec = one_disc(0.55 * kD, 50 * kD, -0.05, -0.2, e, mu, {"left", "right"});
  ImpactRecord r = impact(spec, Wall::Left, 100);
  std::cout << "[measured] sliding impact on the left wall: J = (" << r.jx << ", " << r.jy << ") N s, J_t / J_n = "
            << r.jy / r.jx << "\n";
  EXPECT_GT(r.jx, 0);
  EXPECT_GT(r.jy, 0);  // friction on a particle moving down the wall is upward
  EXPECT_NEAR(r.jy / r.jx, mu, 1e-5);
  // Momentum: wall impulse plus gravity's over the run.
  EXPECT_NEAR(r.jx, r.dpx, 1e-6 * r.jx);
  EXPECT_NEAR(r.jy - r.m * kG * 100 * 2.5e-5, r.dpy, 1e-3 * r.jy);
}

TEST(Box2DWallLoads, FloorPushesUpAndLoadsAreZeroWhenNotRecording) {
  json spec = one_disc(5 * kD, 0.5 * kD + 1e-4, 0, -0.3, 0.5, 0.5, {"floor", "left", "right"});
  ImpactRecord r = impact(spec, Wall::Floor, 200);
  EXPECT_GT(r.jy, 0);
  EXPECT_EQ(r.onsets, 1);
  auto b = make_backend(spec);
  ASSERT_TRUE(run_steps(*b, 200, [&] { EXPECT_EQ(b->wall_loads()[Wall::Floor].fy, 0.0); }));
}

}  // namespace
}  // namespace shaker::test::b2d
