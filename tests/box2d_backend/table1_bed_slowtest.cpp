// The Table 1 bed (1000 discs, W = 50 d, Gamma 1.61, e 0.8, mu 1) on Box2D: it stays in the box,
// overlaps stay small, the walls carry the weight on average over whole cycles, and the cost per
// step is printed for the benchmark record.

#include <chrono>
#include <ctime>
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "box2d_scenes.h"

namespace shaker::test::b2d {
namespace {

TEST(Box2DTable1Bed, ShakesContainedAndBalanced) {
  json spec = {{"particles", {{"bed_depth_over_d", 20}, {"diameter", {{"min", 0.9e-3}, {"max", 1.1e-3}}}, {"density", kRho}}},
               {"container", {{"width_over_d", 50}, {"wall_height_over_d", 100}}},
               {"vibration", {{"frequency", 20}, {"gamma", 1.61}, {"ramp_cycles", 1}}},
               {"materials", materials(0.8, 1.0, 0.8, 1.0)},
               {"backend", "box2d"}};
  Scene scene = parse_scene(spec);
  ASSERT_EQ(scene.particles.count, 1000);
  auto b = create_box2d_backend(scene, 1);
  ASSERT_TRUE(run_steps(*b, steps_for(*b, 0.2)));
  b->start_vibration();
  ASSERT_TRUE(run_steps(*b, 2000));  // the ramp cycle
  ParticleState s;
  b->read_state(s);
  double weight = 0;
  for (double m : s.m) weight += m * kG;

  // Cost without wall-load recording (no contact listener for Table 1 materials), one cycle.
  auto cpu_now = [] { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; };
  auto wall_now = [] { return std::chrono::steady_clock::now(); };
  double cpu0 = cpu_now();
  auto w0 = wall_now();
  ASSERT_TRUE(run_steps(*b, 2000));
  const double cpu_plain = (cpu_now() - cpu0) / 2000, wall_plain = std::chrono::duration<double>(wall_now() - w0).count() / 2000;

  b->record_wall_loads(true);
  const int cycles = 2;
  double fy_sum = 0, max_penetration = 0, seconds = 0, cpu = 0;
  long contacts = 0;
  for (long i = 0; i < cycles * 2000L; ++i) {
    auto t0 = wall_now();
    double c0 = cpu_now();
    b->step();
    cpu += cpu_now() - c0;
    seconds += std::chrono::duration<double>(wall_now() - t0).count();
    ASSERT_EQ(b->failure(), nullptr);
    const WallLoads& w = b->wall_loads();
    fy_sum += w[Wall::Floor].fy + w[Wall::Left].fy + w[Wall::Right].fy;
    if (i % 100 == 0) {
      contacts += b->contact_count();
      b->read_state(s);
      const double yc = b->container().y, W = scene.container.width;
      for (std::size_t k = 0; k < s.size(); ++k) {
        const double r = 0.5 * s.d[k];
        max_penetration = std::max({max_penetration, r - s.x[k], s.x[k] + r - W, r - (s.y[k] - yc)});
      }
    }
  }
  const double steps = cycles * 2000.0;
  std::cout << "[measured] Table 1 bed on Box2D, spc 2000, (8,3): no recording " << wall_plain * 1e6 << " us/step wall, "
            << cpu_plain * 1e6 << " us/step CPU (" << cpu_plain / 1000 * 1e9 << " ns/particle-step); recording wall loads "
            << seconds / steps * 1e6 << " us/step wall, " << cpu / steps * 1e6 << " us/step CPU; "
            << static_cast<double>(contacts) / (steps / 100) / 1000 << " touching contacts per particle; "
            << "cycle-mean wall force / weight " << fy_sum / steps / weight << ", max wall penetration "
            << max_penetration / kD << " d\n";
  // Over whole cycles the bed's momentum returns (up to its slow compaction), so the walls carry M g.
  EXPECT_NEAR(fy_sum / steps / weight, 1.0, 0.02);
  EXPECT_LT(max_penetration, 0.03 * kD);
}

}  // namespace
}  // namespace shaker::test::b2d
