// The kinematic container follows y = A(tau) sin(omega tau) to float rounding, with no drift.

#include <cmath>
#include <iostream>
#include <numbers>

#include <gtest/gtest.h>

#include "box2d_scenes.h"
#include "scene/container_motion.h"

namespace shaker::test::b2d {
namespace {

json vibrated_one_disc(double amplitude, int ramp_cycles) {
  json spec = one_disc(5 * kD, 0.6 * kD, 0, 0, 0.8, 0.5, {"floor", "left", "right"});
  spec["vibration"] = {{"frequency", 20}, {"amplitude", amplitude}, {"ramp_cycles", ramp_cycles}};
  return spec;
}

TEST(Box2DContainer, StillBeforeVibrationStarts) {
  auto b = make_backend(vibrated_one_disc(1e-3, 1));
  ASSERT_TRUE(run_steps(*b, 500));
  EXPECT_EQ(b->container().y, 0.0);
  EXPECT_EQ(b->container().vy, 0.0);
}

TEST(Box2DContainer, FollowsSineWithoutDrift) {
  const double a = 1e-3, f = 20, omega = 2 * std::numbers::pi * f;
  const json spec = vibrated_one_disc(a, 1);
  auto b = make_backend(spec);
  ASSERT_EQ(b->dt(), 1.0 / f / 2000);  // default box2d.steps_per_cycle
  ASSERT_TRUE(run_steps(*b, 400));     // some still steps first: the motion starts at t0, not t = 0
  const double t0 = b->time();
  b->start_vibration();
  ContainerMotion motion(parse_scene(spec).vibration);
  motion.start(t0);

  const long steps_per_cycle = 2000, ramp_steps = steps_per_cycle, cycles_after_ramp = 100;
  double max_err_ramp = 0, max_err = 0, err_first_cycle = 0, err_last_cycle = 0;
  for (long i = 1; i <= ramp_steps + cycles_after_ramp * steps_per_cycle; ++i) {
    b->step();
    ASSERT_EQ(b->failure(), nullptr);
    const double tau = b->time() - t0;
    const double y = b->container().y;
    if (i <= ramp_steps) {
      max_err_ramp = std::max(max_err_ramp, std::abs(y - motion.y(b->time())));
    } else {
      double err = std::abs(y - a * std::sin(omega * tau));
      max_err = std::max(max_err, err);
      if (i <= 2 * ramp_steps) err_first_cycle = std::max(err_first_cycle, err);
      if (i > ramp_steps + (cycles_after_ramp - 1) * steps_per_cycle) err_last_cycle = std::max(err_last_cycle, err);
    }
  }
  std::cout << "[measured] max |y - y_target| / a: ramp " << max_err_ramp / a << ", after ramp " << max_err / a
            << " (first cycle " << err_first_cycle / a << ", cycle 100 " << err_last_cycle / a << ")\n";
  EXPECT_LT(max_err_ramp, 1e-6 * a);
  EXPECT_LT(max_err, 1e-6 * a);
  // No drift: the last cycle is no worse than float rounding allows (same bound as the first).
  EXPECT_LT(err_last_cycle, 1e-6 * a);
}

TEST(Box2DContainer, ReportsTheVelocityItMovedWith) {
  // vy is the secant velocity of the last step (what a particle resting on the floor moves with).
  // The secant of float positions is itself uncertain by ~ulp(y) / dt = 6e-8 mm / 25 us = 2.4e-6 m/s.
  const double a = 1e-3;
  auto b = make_backend(vibrated_one_disc(a, 0));
  b->start_vibration();
  double y_prev = b->container().y;
  ASSERT_TRUE(run_steps(*b, 3000, [&] {
    const double secant = (b->container().y - y_prev) / b->dt();
    EXPECT_NEAR(b->container().vy, secant, 1e-5);
    y_prev = b->container().y;
  }));
}

}  // namespace
}  // namespace shaker::test::b2d
