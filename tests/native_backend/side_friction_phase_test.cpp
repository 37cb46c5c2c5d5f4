// materials.particle_wall.side_friction_phase_deg: the side walls rub only inside the given
// windows of the container's phase (the floor keeps its friction); outside them their tangential
// load is exactly zero. Box2D refuses the field rather than run without the gate.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "box2d_backend/box2d_backend.h"
#include "native_backend/native_backend.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"
#include "util/spec_error.h"

namespace shaker {
namespace {

nlohmann::json gated_bed(nlohmann::json windows) {
  nlohmann::json s = test::small_shaken_bed(200, 15);
  s["materials"]["particle_wall"]["side_friction_phase_deg"] = windows;
  return s;
}


TEST(SideFrictionPhase, ParsesWindowsAndWrapsThrough360) {
  const Scene s = parse_scene(gated_bed({{265, 45}, {100, 120}}));
  ASSERT_EQ(s.materials.side_friction_phase.size(), 2u);
  EXPECT_TRUE(s.materials.side_friction_phase[0].contains(300));
  EXPECT_TRUE(s.materials.side_friction_phase[0].contains(10));
  EXPECT_FALSE(s.materials.side_friction_phase[0].contains(100));
  EXPECT_TRUE(s.materials.side_friction_phase[1].contains(110));
}

TEST(SideFrictionPhase, BadWindowsNameTheField) {
  EXPECT_NE(test::spec_error_of(gated_bed({{10, 400}})).find("/materials/particle_wall/side_friction_phase_deg/0/1"), std::string::npos);
  EXPECT_NE(test::spec_error_of(gated_bed({{10, 10}})).find("/materials/particle_wall/side_friction_phase_deg/0: an empty window"),
            std::string::npos);
  EXPECT_NE(test::spec_error_of(gated_bed(nlohmann::json::array())).find("expected [[from_deg, to_deg]"), std::string::npos);
  EXPECT_NE(test::spec_error_of(gated_bed({{10, "x"}})).find("/side_friction_phase_deg/0"), std::string::npos);
}

TEST(SideFrictionPhase, SideWallsRubOnlyInsideTheWindow) {
  // Friction on the side walls for phi in [0, 180) only: in the other half-cycle their load along
  // them (fy, vertical walls) is exactly zero; inside the window it is not.
  const Scene s = parse_scene(gated_bed({{0, 180}}));
  auto b = create_native_backend(s, 1);
  b->advance(std::lround(0.1 / b->dt()));  // settle a little, friction on (shaking has not started)
  b->start_vibration();
  b->record_wall_loads(true);
  const long spc = std::lround(1 / (20 * b->dt()));
  double inside = 0, outside = 0, outside_normal = 0;
  for (long k = 0; k < 3 * spc; ++k) {
    // Step k ends with the force evaluation at t = (k + 1) dt after the start: its phase decides.
    const double turns = static_cast<double>((k + 1) % spc) / static_cast<double>(spc);
    b->step();
    const WallLoads& l = b->wall_loads();
    const double ft = std::abs(l[Wall::Left].fy) + std::abs(l[Wall::Right].fy);
    if (turns < 0.5 - 1e-9) inside += ft;
    else if (turns > 0.5 + 1e-9) outside += ft, outside_normal += std::abs(l[Wall::Left].fx) + std::abs(l[Wall::Right].fx);
  }
  ASSERT_EQ(b->failure(), nullptr);
  EXPECT_GT(inside, 0.0);
  EXPECT_GT(outside_normal, 0.0);  // the walls still push: only their friction is off
  EXPECT_EQ(outside, 0.0);
}

TEST(SideFrictionPhase, Box2DRefusesTheGate) {
  nlohmann::json spec = gated_bed({{0, 180}});
  spec["backend"] = "box2d";
  const Scene s = parse_scene(spec);
  try {
    create_box2d_backend(s, 1);
    FAIL() << "Box2D accepted a phase-gated friction";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.path(), "/materials/particle_wall/side_friction_phase_deg");
  }
}

}  // namespace
}  // namespace shaker
