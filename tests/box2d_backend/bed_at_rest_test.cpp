// A settled bed in a still container: the walls carry exactly its weight (momentum balance of
// Box2D's impulses), and the default restitution threshold lets it come to rest.

#include <cmath>
#include <iomanip>
#include <iostream>

#include <gtest/gtest.h>

#include "box2d_scenes.h"

namespace shaker::test::b2d {
namespace {

struct BedLoads {
  double weight = 0;              // N
  double floor_fy = 0, walls_fy = 0, walls_fx = 0;  // step means (N)
  double rms_speed = 0;           // m/s at the end of settling
};

BedLoads settle_and_measure(double mu_pw) {
  auto b = make_backend(bed(100, 10, 0.8, 0.5, mu_pw));
  EXPECT_TRUE(run_steps(*b, steps_for(*b, 0.3)));  // pour and settle, container still
  ParticleState s;
  b->read_state(s);
  BedLoads r;
  double v2 = 0;
  for (std::size_t i = 0; i < s.size(); ++i) r.weight += s.m[i] * kG, v2 += s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i];
  r.rms_speed = std::sqrt(v2 / static_cast<double>(s.size()));
  b->record_wall_loads(true);
  const long n = 2000;
  EXPECT_TRUE(run_steps(*b, n, [&] {
    const WallLoads& w = b->wall_loads();
    r.floor_fy += w[Wall::Floor].fy / n;
    r.walls_fy += (w[Wall::Left].fy + w[Wall::Right].fy) / n;
    r.walls_fx += (w[Wall::Left].fx + w[Wall::Right].fx) / n;
  }));
  return r;
}

TEST(Box2DBedAtRest, FloorCarriesTheWeightWithFrictionlessWalls) {
  BedLoads r = settle_and_measure(0.0);
  std::cout << std::setprecision(8) << "[measured] 100 discs, mu_pw = 0: floor / weight = " << r.floor_fy / r.weight
            << ", walls fy = " << r.walls_fy << " N, rms speed after 0.3 s = " << r.rms_speed << " m/s\n";
  EXPECT_NEAR(r.floor_fy / r.weight, 1.0, 0.005);
  // With a threshold below g dt / (1 - e) discs micro-bounce forever at e g dt / (1 - e); the
  // default 1.5 g dt / (1 - e) must bring the poured bed to rest.
  EXPECT_LT(r.rms_speed, 1e-3 * std::sqrt(kG * kD));
  EXPECT_EQ(r.walls_fy, 0.0);  // frictionless walls push only horizontally
  EXPECT_NEAR(r.walls_fx / r.weight, 0.0, 1e-3);  // the two side walls' pushes cancel
}

TEST(Box2DBedAtRest, FloorAndWallsCarryTheWeightWithWallFriction) {
  BedLoads r = settle_and_measure(1.0);
  std::cout << std::setprecision(8) << "[measured] 100 discs, mu_pw = 1: floor / weight = " << r.floor_fy / r.weight
            << ", walls / weight = " << r.walls_fy / r.weight << ", rms speed = " << r.rms_speed << " m/s\n";
  EXPECT_NEAR((r.floor_fy + r.walls_fy) / r.weight, 1.0, 0.005);
  EXPECT_GE(r.walls_fy, 0.0);  // wall friction can only hold the bed up
  EXPECT_LT(r.rms_speed, 1e-3 * std::sqrt(kG * kD));
}

}  // namespace
}  // namespace shaker::test::b2d
