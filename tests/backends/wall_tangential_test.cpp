// Each disc's tangential side-wall force (ParticleState::wall_tangential, frames' wall_tangential_force)
// on both backends against the closed forms of a disc on a still leaning wall: rolling, friction
// holds k/(1+k) m g sin(phi) up the slope on average; sliding, it is mu m g cos(phi).

#include <cmath>

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "scene/scene_json.h"
#include "support/leaning_wall_scenes.h"

namespace shaker {
namespace {

/// The force's mean over [t, 2 t], read after every step (a soft tangential spring rings about its
/// mean while the disc rolls; the mean is the closed form's).
double wall_force_after(const nlohmann::json& spec, double t) {
  const Scene s = parse_scene(spec);
  auto b = find_backend(s.backend, "/backend").create(s, 1);
  EXPECT_TRUE(b->report_wall_tangential(true));
  const long n = std::lround(t / b->dt());
  b->advance(n);
  ParticleState st;
  double sum = 0;
  for (long k = 0; k < n; ++k) {
    b->step();
    b->read_state(st);
    if (st.wall_tangential.size() != 1u) return NAN;
    sum += st.wall_tangential[0];
  }
  return sum / static_cast<double>(n);
}

class WallTangential : public ::testing::TestWithParam<std::string> {};

TEST_P(WallTangential, ARollingDiscFeelsFrictionOfTwoSeventhsOfItsWeightAlongTheSlope) {
  const double tilt = 60, phi = test::deg(90 - tilt), mu = 0.5;
  ASSERT_GT(mu, test::rolling_friction_threshold(phi));
  const double expected = test::kSolidSphereK / (1 + test::kSolidSphereK) * test::lean_disc_mass() * test::kLeanG * std::sin(phi);
  EXPECT_NEAR(wall_force_after(test::disc_on_leaning_wall(tilt, mu, GetParam()), 0.02), expected, 0.03 * expected);
}

TEST_P(WallTangential, ASlidingDiscFeelsMuTimesTheNormalLoad) {
  const double tilt = 33, phi = test::deg(90 - tilt), mu = 0.2;
  ASSERT_LT(mu, test::rolling_friction_threshold(phi));
  const double expected = mu * test::lean_disc_mass() * test::kLeanG * std::cos(phi);
  EXPECT_NEAR(wall_force_after(test::disc_on_leaning_wall(tilt, mu, GetParam()), 0.03), expected, 0.03 * expected);
}

TEST_P(WallTangential, OnTheRightWallUpTheWallIsPositiveToo) {
  const double tilt = 33, phi = test::deg(90 - tilt), mu = 0.2;
  nlohmann::json spec = test::disc_on_leaning_wall(tilt, mu, GetParam());  // mirrored onto the right wall
  const double W = spec["container"]["width"].get<double>();
  spec["container"]["walls"] = {"right"};
  spec["container"]["wall_tilt_deg"] = {{"right", tilt}};
  spec["particles"]["list"][0]["x"] = W - spec["particles"]["list"][0]["x"].get<double>();
  const double expected = mu * test::lean_disc_mass() * test::kLeanG * std::cos(phi);
  EXPECT_NEAR(wall_force_after(spec, 0.03), expected, 0.03 * expected);
}

TEST_P(WallTangential, ADiscAwayFromTheWallsFeelsNone) {
  nlohmann::json spec = test::disc_on_leaning_wall(0, 0.5, GetParam());
  spec["particles"]["list"][0]["x"] = 0.005;  // mid-container, falling freely
  EXPECT_EQ(wall_force_after(spec, 0.01), 0.0);
}

INSTANTIATE_TEST_SUITE_P(BothBackends, WallTangential, ::testing::Values("native", "box2d"));

}  // namespace
}  // namespace shaker
