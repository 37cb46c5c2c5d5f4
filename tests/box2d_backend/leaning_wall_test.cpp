// Box2D's leaning side wall (a turned box of the kinematic container) against the closed forms of
// tests/support/leaning_wall_scenes.h: a disc rolls or slides down a still wall leaning outward as
// the incline's Coulomb threshold says, and rests in the V of two frictionless walls with the
// statics' loads. Box2D's contacts are rigid (no overlap law), so the V's position is not tested.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "box2d_scenes.h"
#include "backend/side_wall_frame.h"
#include "support/leaning_wall_scenes.h"

namespace shaker::test::b2d {
namespace {

using test::deg;

double measured_slope_acceleration(const json& spec) {
  const Scene s = parse_scene(spec);
  auto b = create_box2d_backend(s, 1);
  return test::slope_acceleration(*b, s);
}

TEST(Box2DLeaningWall, DiscRollsOrSlidesDownAStillWallAsCoulombSays) {
  struct Case {
    double tilt_deg, mu;
  };
  for (Case c : {Case{60, 1.0}, Case{57, 0.2}, Case{53, 0.2}, Case{60, 0.1}, Case{40, 0.0}}) {
    const double phi = deg(90 - c.tilt_deg);
    const double want = test::incline_acceleration(phi, c.mu);
    const double got = measured_slope_acceleration(test::disc_on_leaning_wall(c.tilt_deg, c.mu, "box2d"));
    std::printf("[measured] Box2D tilt %.0f deg, mu %.2f (%s): a = %.4f m/s^2, closed form %.4f\n", c.tilt_deg, c.mu,
                c.mu >= test::rolling_friction_threshold(phi) ? "rolls" : "slides", got, want);
    EXPECT_NEAR(got, want, 0.01 * want) << "tilt " << c.tilt_deg << " mu " << c.mu;
  }
}

TEST(Box2DLeaningWall, DiscInAVTakesTheStaticsLoads) {
  for (double tilt : {30.0, 45.0, 50.0}) {  // the contact above the walls' rounded feet
    const Scene s = parse_scene(test::disc_in_v(tilt, "box2d"));
    auto b = create_box2d_backend(s, 1);
    ASSERT_TRUE(run_steps(*b, steps_for(*b, 0.2)));
    b->record_wall_loads(true);
    // Box2D's wall loads are the step's impulses over the step: average a few steps.
    WallLoads sum;
    const int n = 20;
    for (int k = 0; k < n; ++k) {
      b->step();
      for (int w = 1; w < 3; ++w) sum.wall[w].fx += b->wall_loads().wall[w].fx / n, sum.wall[w].fy += b->wall_loads().wall[w].fy / n;
    }
    const double mg = test::lean_disc_mass() * test::kLeanG, th = deg(tilt);
    const SideWallFrame fl = side_wall_frame(s.container, Wall::Left);
    EXPECT_NEAR(sum[Wall::Left].fy, mg / 2, 0.01 * mg) << tilt;
    EXPECT_NEAR(sum[Wall::Right].fy, mg / 2, 0.01 * mg) << tilt;
    EXPECT_NEAR(sum[Wall::Left].fx, mg / (2 * std::tan(th)), 0.01 * mg) << tilt;
    EXPECT_NEAR(sum[Wall::Right].fx, -mg / (2 * std::tan(th)), 0.01 * mg) << tilt;
    EXPECT_NEAR(normal(fl, sum[Wall::Left]), mg / (2 * std::sin(th)), 0.01 * mg) << tilt;
    EXPECT_NEAR(along(fl, sum[Wall::Left]), 0.0, 0.02 * mg) << tilt;  // float rounding of the solver
  }
}

}  // namespace
}  // namespace shaker::test::b2d
