// No particle leaves the container or sinks into a wall: Gamma <= 4 with the default 100 d walls,
// Gamma = 10 with walls 400 d tall (shorter walls lose particles over the top: that is the physics of
// an open box, shared notes section 3). Small beds and few cycles keep the test quick.

#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "box2d_scenes.h"

namespace shaker::test::b2d {
namespace {

struct Extremes {
  double max_penetration = 0;  // deepest reach of a disc surface past a nominal wall face (m)
  double max_height = 0;       // highest disc centre above the floor (m)
  bool failed = false;
};

Extremes shake(double gamma, double wall_height_over_d, int cycles) {
  json spec = bed(100, 10, 0.8, 1.0, 1.0);
  spec["container"]["wall_height_over_d"] = wall_height_over_d;
  spec["vibration"] = {{"frequency", 20}, {"gamma", gamma}, {"ramp_cycles", 1}};
  Scene scene = parse_scene(spec);
  auto b = create_box2d_backend(scene, 1);
  Extremes x;
  if (!run_steps(*b, steps_for(*b, 0.1))) return x.failed = true, x;
  b->start_vibration();
  ParticleState s;
  const double W = scene.container.width;
  x.failed = !run_steps(*b, (cycles + 1) * 2000L, [&] {
    b->read_state(s);
    const double yc = b->container().y;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double r = 0.5 * s.d[i];
      x.max_penetration = std::max({x.max_penetration, r - s.x[i], s.x[i] + r - W, r - (s.y[i] - yc)});
      x.max_height = std::max(x.max_height, s.y[i] - yc);
    }
  });
  if (b->failure()) std::cout << "failure: " << b->failure()->to_json().dump() << "\n";
  return x;
}

void expect_contained(double gamma, double walls_over_d) {
  Extremes x = shake(gamma, walls_over_d, 3);
  std::cout << "[measured] Gamma " << gamma << ", walls " << walls_over_d << " d: max penetration "
            << x.max_penetration / kD << " d, max height " << x.max_height / kD << " d\n";
  EXPECT_FALSE(x.failed);
  // Resting penetration is at most the linear slop (0.005 d). Impacts add up to about one step of
  // travel: a column landing on its bottom disc is resolved by 8 velocity iterations, not exactly,
  // and position correction then pushes back. Measured 0.006 / 0.013 / 0.016 d at Gamma 1.61 / 4 / 10;
  // one step at 1 m/s is 0.025 d. A disc inside a wall (>= 0.5 d) would be a failure of containment.
  EXPECT_LT(x.max_penetration, 0.03 * kD);
  EXPECT_LT(x.max_height, walls_over_d * kD);
}

TEST(Box2DContainment, NoEscapeAtGamma1_61) { expect_contained(1.61, 100); }
TEST(Box2DContainment, NoEscapeAtGamma4) { expect_contained(4, 100); }
TEST(Box2DContainment, NoEscapeAtGamma10WithTallWalls) { expect_contained(10, 400); }

}  // namespace
}  // namespace shaker::test::b2d
