// A leaning side wall against the closed forms of tests/support/leaning_wall_scenes.h: a disc rolls
// or slides down a still wall leaning outward as the incline's Coulomb threshold says, a disc rests
// in the V of two walls with the statics' loads, a frictionless slide has the incline's g sin(phi),
// and a disc dropped onto an oscillating leaning wall rebounds with the restitution of the wall's
// normal. A tilt of 0 is the vertical container, bit for bit.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "native_backend/native_backend.h"
#include "scene/scene_json.h"
#include "backend/side_wall_frame.h"
#include "support/leaning_wall_scenes.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

using test::deg;

double measured_slope_acceleration(const nlohmann::json& spec) {
  const Scene s = parse_scene(spec);
  auto b = create_native_backend(s, 1);
  return test::slope_acceleration(*b, s);
}

struct SlopeCase {
  double tilt_deg, mu;
};

TEST(LeaningWall, DiscRollsOrSlidesDownAStillWallAsCoulombSays) {
  // phi = 90 - tilt; mu = 0.2 rolls while tan(phi) <= 3.5 mu = 0.7 (phi <= 35.0 deg, tilt >= 55.0).
  for (SlopeCase c : {SlopeCase{60, 1.0}, SlopeCase{57, 0.2}, SlopeCase{53, 0.2}, SlopeCase{60, 0.1}, SlopeCase{45, 0.3}}) {
    const double phi = deg(90 - c.tilt_deg);
    const double want = test::incline_acceleration(phi, c.mu);
    const double got = measured_slope_acceleration(test::disc_on_leaning_wall(c.tilt_deg, c.mu, "native"));
    const bool rolls = c.mu >= test::rolling_friction_threshold(phi);
    std::printf("[measured] tilt %.0f deg, mu %.2f (%s): a = %.4f m/s^2, closed form %.4f\n", c.tilt_deg, c.mu,
                rolls ? "rolls" : "slides", got, want);
    EXPECT_NEAR(got, want, 0.01 * want) << "tilt " << c.tilt_deg << " mu " << c.mu;
  }
}

TEST(LeaningWall, FrictionlessSlideHasTheInclinesAcceleration) {
  const double got = measured_slope_acceleration(test::disc_on_leaning_wall(40, 0.0, "native"));
  EXPECT_NEAR(got, test::kLeanG * std::sin(deg(50)), 1e-3 * test::kLeanG);
}

TEST(LeaningWall, DiscInAVTakesTheStaticsLoads) {
  for (double tilt : {30.0, 45.0, 50.0}) {
    const Scene s = parse_scene(test::disc_in_v(tilt, "native"));
    auto b = create_native_backend(s, 1);
    b->advance(std::lround(0.2 / b->dt()));
    b->record_wall_loads(true);
    b->step();
    const WallLoads& l = b->wall_loads();
    const double mg = test::lean_disc_mass() * test::kLeanG, th = deg(tilt);
    const SideWallFrame fl = side_wall_frame(s.container, Wall::Left), fr = side_wall_frame(s.container, Wall::Right);
    EXPECT_NEAR(l[Wall::Left].fy, mg / 2, 1e-3 * mg) << tilt;
    EXPECT_NEAR(l[Wall::Right].fy, mg / 2, 1e-3 * mg) << tilt;
    EXPECT_NEAR(l[Wall::Left].fx, mg / (2 * std::tan(th)), 1e-3 * mg) << tilt;
    EXPECT_NEAR(l[Wall::Right].fx, -mg / (2 * std::tan(th)), 1e-3 * mg) << tilt;
    EXPECT_NEAR(normal(fl, l[Wall::Left]), mg / (2 * std::sin(th)), 1e-3 * mg) << tilt;
    EXPECT_NEAR(normal(fr, l[Wall::Right]), mg / (2 * std::sin(th)), 1e-3 * mg) << tilt;
    EXPECT_NEAR(along(fl, l[Wall::Left]), 0.0, 1e-6 * mg) << tilt;
    // The overlap of the linear spring: N / k_n, so the centre sits where its distance is r - N / k_n.
    ParticleState st;
    b->read_state(st);
    const double delta = mg / (2 * std::sin(th)) / 10580;
    EXPECT_NEAR(fl.distance(st.x[0], st.y[0]), 0.5 * test::kLeanD - delta, 1e-3 * delta) << tilt;
  }
}

TEST(LeaningWall, NormalImpactOnAnOscillatingLeaningWallHasTheWallsRestitution) {
  // A disc launched along the wall's normal at a wall leaning outward 30 deg that oscillates as
  // y = a sin(2 pi f t) (no gravity, no friction): in the wall's frame it rebounds with the
  // normal restitution e_w of the linear law, whatever the phase of the wall's motion.
  const double tilt = 30, th = deg(tilt), e = 0.7, v = 0.5;
  for (double start_d : {2.0, 2.3, 2.6}) {
    nlohmann::json spec = test::disc_on_leaning_wall(tilt, 0.0, "native");
    spec["gravity"] = 0;
    spec["materials"] = test::lean_materials(e, 0.0);
    const double r = test::kLeanD / 2, u = 30 * test::kLeanD, gap = start_d * test::kLeanD;
    // Centre at distance r + gap from the face, moving toward it along -n.
    spec["particles"]["list"][0]["x"] = -u * std::sin(th) + (r + gap) * std::cos(th);
    spec["particles"]["list"][0]["y"] = u * std::cos(th) + (r + gap) * std::sin(th);
    spec["particles"]["list"][0]["vx"] = -v * std::cos(th);
    spec["particles"]["list"][0]["vy"] = -v * std::sin(th);
    spec["vibration"] = {{"frequency", 20}, {"amplitude", 1e-3}, {"ramp_cycles", 0}};
    spec.erase("run");
    spec["native"] = {{"clamp_normal", false}};  // the closed form's law: the dashpot may pull at the end
    const Scene s = parse_scene(spec);
    const SideWallFrame f = side_wall_frame(s.container, Wall::Left);
    auto b = create_native_backend(s, 1);
    b->start_vibration();
    ParticleState st;
    // Wall velocity along its normal at contact: the container moves vertically, v_c = a w cos(w t).
    // Sampled at the last step before the contact and the first after it (free flight in between:
    // no gravity), so no sample carries part of the contact force.
    double vn_in = 0, vw_in = 0, vn_out = 0, vw_out = 0;
    bool touching = false, done = false;
    for (long k = 0; k < 200000 && !done; ++k) {
      b->read_state(st);
      const ContainerState c = b->container();
      const double vn = st.vx[0] * f.nx + st.vy[0] * f.ny, vwn = c.vy * f.ny;
      const double dist = f.distance(st.x[0], st.y[0] - c.y);
      if (!touching && dist >= r) vn_in = vn, vw_in = vwn;
      if (!touching && dist < r) touching = true;
      if (touching && dist >= r) vn_out = vn, vw_out = vwn, done = true;
      b->step();
    }
    ASSERT_TRUE(done);
    // The wall's own normal velocity changes by at most a w^2 t_c over the 35 us contact: 0.1 % of v.
    const double e_meas = (vn_out - vw_out) / -(vn_in - vw_in);
    std::printf("[measured] start %.1f d: e = %.4f (e_w = %.2f)\n", start_d, e_meas, e);
    EXPECT_NEAR(e_meas, e, 0.01) << start_d;
  }
}

}  // namespace
}  // namespace shaker
