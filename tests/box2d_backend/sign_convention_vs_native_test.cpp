// Wall-load sign conventions are the same on both backends for the same scene: a particle thrown
// down and into the left wall is pushed right (fx > 0) and braked upward by friction (fy > 0);
// one dropped on the floor is pushed up.

#include <cmath>

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

/// Sum of the left-wall and floor loads over the steps of the first contact.
std::pair<WallLoad, WallLoad> first_contact_loads(const std::string& backend) {
  nlohmann::json spec = {
      {"particles", {{"density", 2500}, {"list", {{{"x", 0.5e-3 + 2e-6}, {"y", 0.004}, {"d", 1e-3}, {"vx", -0.05}, {"vy", -0.2}}}}}},
      {"container", {{"width", 0.01}, {"walls", {"floor", "left"}}, {"wall_height", 0.02}}},
      {"materials", test::table1_materials()},
      {"gravity", 9.81},
      {"run", {{"settle", false}, {"duration", 0.05}}}};
  Scene s = parse_scene(spec);
  auto b = find_backend(backend, "").create(s, 1);
  b->record_wall_loads(true);
  WallLoad left, floor;
  for (int k = 0; k < 200000 && b->time() < 0.05; ++k) {
    b->step();
    const WallLoads& l = b->wall_loads();
    left.fx += l[Wall::Left].fx, left.fy += l[Wall::Left].fy;
    floor.fx += l[Wall::Floor].fx, floor.fy += l[Wall::Floor].fy;
    left.onsets += l[Wall::Left].onsets, floor.onsets += l[Wall::Floor].onsets;
  }
  return {left, floor};
}

TEST(Box2DSignConvention, WallLoadSignsEqualNativesOnTheSameScene) {
  auto [nl, nf] = first_contact_loads("native");
  auto [bl, bf] = first_contact_loads("box2d");
  EXPECT_GT(nl.fx, 0);
  EXPECT_GT(nl.fy, 0);
  EXPECT_GT(nf.fy, 0);
  EXPECT_EQ(std::signbit(nl.fx), std::signbit(bl.fx));
  EXPECT_EQ(std::signbit(nl.fy), std::signbit(bl.fy));
  EXPECT_EQ(std::signbit(nf.fy), std::signbit(bf.fy));
  EXPECT_GE(nl.onsets, 1);
  EXPECT_GE(bl.onsets, 1);
}

}  // namespace
}  // namespace shaker
