// container.wall_tilt_deg: one angle for both side walls or one each, degrees from the vertical,
// positive outward; the generated bed clears leaning walls; geometry a leaning wall makes
// impossible is refused naming the field.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "scene/packing.h"
#include "scene/scene_json.h"
#include "backend/side_wall_frame.h"
#include "support/small_scenes.h"
#include "util/spec_error.h"

namespace shaker {
namespace {

using nlohmann::json;

json bed(json tilt) {
  json s = {{"particles", {{"count", 1000}, {"diameter", {{"min", 0.9e-3}, {"max", 1.1e-3}}}, {"density", 2500}}},
            {"container", {{"width_over_d", 50}, {"wall_height_over_d", 100}}},
            {"materials", {{"particle_particle", {{"k_n", 5289}, {"nu_n", 0.008337}, {"k_t", 5289}, {"mu", 1.0}}},
                           {"particle_wall", {{"k_n", 10580}, {"nu_n", 0.01667}, {"k_t", 10580}, {"mu", 1.0}}}}},
            {"vibration", {{"frequency", 20}, {"amplitude_over_d", 1.0}}}};
  if (!tilt.is_null()) s["container"]["wall_tilt_deg"] = tilt;
  return s;
}


TEST(WallTilt, OneAngleLeansBothWalls) {
  const Scene s = parse_scene(bed(10));
  EXPECT_DOUBLE_EQ(s.container.tilt_left, 10 * M_PI / 180);
  EXPECT_DOUBLE_EQ(s.container.tilt_right, 10 * M_PI / 180);
  EXPECT_TRUE(s.container.tilted());
}

TEST(WallTilt, EachWallMayHaveItsOwnAngle) {
  const Scene s = parse_scene(bed({{"left", -5}, {"right", 15}}));
  EXPECT_DOUBLE_EQ(s.container.tilt_left, -5 * M_PI / 180);
  EXPECT_DOUBLE_EQ(s.container.tilt_right, 15 * M_PI / 180);
}

TEST(WallTilt, NoTiltIsTheVerticalContainer) {
  const Scene s = parse_scene(bed(nullptr));
  EXPECT_FALSE(s.container.tilted());
  EXPECT_EQ(s.container.tilt_left, 0.0);
}

TEST(WallTilt, OutOfRangeNamesTheFieldAndTheRange) {
  const std::string e = test::spec_error_of(bed(80));
  EXPECT_NE(e.find("/container/wall_tilt_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("[-75, 75]"), std::string::npos) << e;
  const std::string e2 = test::spec_error_of(bed({{"left", 0}, {"right", -90}}));
  EXPECT_NE(e2.find("/container/wall_tilt_deg/right"), std::string::npos) << e2;
  const std::string e3 = test::spec_error_of(bed({{"left", 0}, {"rigth", 5}}));
  EXPECT_NE(e3.find("rigth"), std::string::npos) << e3;
  const std::string e4 = test::spec_error_of(bed("steep"));
  EXPECT_NE(e4.find("/container/wall_tilt_deg"), std::string::npos) << e4;
}

TEST(WallTilt, TiltingAWallTheContainerLacksIsAnError) {
  json s = bed({{"left", 5}});
  s["container"]["walls"] = {"floor", "right"};
  const std::string e = test::spec_error_of(s);
  EXPECT_NE(e.find("tilts the left wall"), std::string::npos) << e;
}

TEST(WallTilt, WallsThatMeetBelowTheirTopAreRefused) {
  // W = 50 d, walls 100 d tall: leaning inward by 15 deg each they meet 93 d above the floor.
  const std::string e = test::spec_error_of(bed(-15));
  EXPECT_NE(e.find("/container/wall_tilt_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("meet 93.3"), std::string::npos) << e;
  EXPECT_EQ(test::spec_error_of(bed(-12)), "");
}

TEST(WallTilt, ABedTooLargeForAnInwardLeaningContainerIsRefused) {
  json s = bed(-12);
  // The walls would meet 117.6 d up: the triangle holds about 2 200 lattice points, not 3 000.
  s["particles"]["count"] = 3000;
  const std::string e = test::spec_error_of(s);
  EXPECT_NE(e.find("/container/wall_tilt_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("no room"), std::string::npos) << e;
}

TEST(WallTilt, GeneratedBedClearsLeaningWalls) {
  for (json tilt : {json(20), json(-10), json({{"left", -5}, {"right", 15}})}) {
    const Scene s = parse_scene(bed(tilt));
    const auto ps = initial_particles(s);
    ASSERT_EQ(ps.size(), 1000u);
    const SideWallFrame l = side_wall_frame(s.container, Wall::Left), r = side_wall_frame(s.container, Wall::Right);
    double closest = INFINITY;
    for (const auto& p : ps) {
      closest = std::min({closest, l.distance(p.x, p.y) - p.d / 2, r.distance(p.x, p.y) - p.d / 2});
      EXPECT_GE(p.y, p.d / 2);
    }
    EXPECT_GE(closest, 0.0) << tilt.dump();
    // The rows reach the walls: the closest disc is within a lattice pitch of one.
    EXPECT_LT(closest, 1.05 * s.particles.d_max) << tilt.dump();
  }
}

TEST(WallTilt, AnOutwardLeaningContainerHoldsMoreDiscsPerRow) {
  const auto flat = initial_particles(parse_scene(bed(nullptr)));
  const auto wide = initial_particles(parse_scene(bed(20)));
  double top_flat = 0, top_wide = 0;
  for (const auto& p : flat) top_flat = std::max(top_flat, p.y);
  for (const auto& p : wide) top_wide = std::max(top_wide, p.y);
  EXPECT_LT(top_wide, top_flat);
}

TEST(WallTilt, ExplicitParticleBehindALeaningWallIsRefused) {
  // Wall leaning inward 20 deg: at y = 10 mm its face is at x = 3.64 mm; a disc at x = 2 mm is behind it.
  json s = {{"particles", {{"list", {{{"x", 0.002}, {"y", 0.01}, {"d", 0.001}}}}, {"density", 2500}}},
            {"container", {{"width", 0.05}, {"wall_height", 0.05}, {"wall_tilt_deg", {{"left", -20}}}}},
            {"materials", {{"particle_particle", {{"k_n", 5289}, {"nu_n", 0.008337}}}}},
            {"run", {{"duration", 0.01}}}};
  const std::string e = test::spec_error_of(s);
  EXPECT_NE(e.find("/particles/list/0/x"), std::string::npos) << e;
  s["particles"]["list"][0]["x"] = 0.0045;
  EXPECT_EQ(test::spec_error_of(s), "");
}

TEST(SideWallFrame, ProjectsALoadOntoTheWall) {
  ContainerSpec c;
  c.width = 0.05, c.tilt_left = 30 * M_PI / 180, c.tilt_right = -30 * M_PI / 180;
  const SideWallFrame l = side_wall_frame(c, Wall::Left), r = side_wall_frame(c, Wall::Right);
  // A load of 1 N straight up: along the left wall cos 30, into the bed (its normal) sin 30.
  EXPECT_NEAR(l.along(0, 1), std::cos(M_PI / 6), 1e-15);
  EXPECT_NEAR(l.normal(0, 1), 0.5, 1e-15);
  // The right wall leans inward: an upward load presses the bed away from it.
  EXPECT_NEAR(r.normal(0, 1), -0.5, 1e-15);
  // The backends' walls by name, and a wall load's components.
  WallLoad push;
  push.fx = -1;
  EXPECT_NEAR(normal(side_wall_frame(c, Wall::Right), push), std::cos(M_PI / 6), 1e-15);
  EXPECT_NEAR(along(side_wall_frame(c, Wall::Right), push), std::sin(M_PI / 6), 1e-15);
  // Distances: the feet are on the faces; the width at height y.
  EXPECT_NEAR(l.distance(0, 0), 0, 1e-18);
  EXPECT_NEAR(r.distance(0.05, 0), 0, 1e-18);
  EXPECT_NEAR(width_at(c, 0.01), 0.05 + 0.01 * std::tan(M_PI / 6) - 0.01 * std::tan(M_PI / 6), 1e-15);
  // A point 1 mm inside the left face along its normal.
  EXPECT_NEAR(l.distance(-0.02 * std::sin(M_PI / 6) + 1e-3 * std::cos(M_PI / 6), 0.02 * std::cos(M_PI / 6) + 1e-3 * std::sin(M_PI / 6)),
              1e-3, 1e-15);
}

}  // namespace
}  // namespace shaker
