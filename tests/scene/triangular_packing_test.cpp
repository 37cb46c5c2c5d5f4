// The triangular initial packing: touching discs of one diameter, rows of n and n - 1 in turn,
// every interior disc with six neighbours at one diameter, nothing overlapping a disc or a wall;
// and the loader's refusals.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "scene/packing.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"
#include "util/spec_error.h"

namespace shaker {
namespace {

using nlohmann::json;

json bed() {
  return {{"particles", {{"count", 1000}, {"diameter", 1e-3}, {"density", 2500}, {"packing", "triangular"}}},
          {"container", {{"width_over_d", 50}, {"wall_height_over_d", 100}}},
          {"materials", {{"particle_particle", {{"k_n", 5289}, {"nu_n", 0.008337}, {"k_t", 5289}, {"mu", 1.0}}},
                         {"particle_wall", {{"k_n", 10580}, {"nu_n", 0.01667}, {"k_t", 10580}, {"mu", 1.0}}}}},
          {"vibration", {{"frequency", 20}, {"amplitude_over_d", 1.0}}}};
}

TEST(TriangularPacking, TouchingDiscsWithSixNeighboursAndNoOverlap) {
  const Scene s = parse_scene(bed());
  const auto p = initial_particles(s);
  ASSERT_EQ(p.size(), 1000u);
  const double d = 1e-3, W = s.container.width;
  // Rows of 50 and 49 discs in turn: the first row fills the floor wall to wall.
  int first_row = 0;
  for (const auto& q : p) first_row += std::abs(q.y - 0.5 * d) < 1e-12;
  EXPECT_EQ(first_row, 50);
  int interior = 0, six = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p[i].x - 0.5 * d, -1e-12) << i;
    EXPECT_LE(p[i].x + 0.5 * d, W + 1e-12) << i;
    int touching = 0;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (i == j) continue;
      const double r = std::hypot(p[i].x - p[j].x, p[i].y - p[j].y);
      ASSERT_GE(r, d * (1 - 1e-9)) << i << " " << j;
      touching += r < d * (1 + 1e-9);
    }
    // Away from the walls, the floor and the top rows a disc has six touching neighbours.
    if (p[i].x > 2 * d && p[i].x < W - 2 * d && p[i].y > 2 * d && p[i].y < 15 * d) {
      ++interior;
      six += touching == 6;
    }
  }
  EXPECT_GT(interior, 400);
  EXPECT_EQ(six, interior);
}

TEST(TriangularPacking, SeedsDifferOnlyInTheVelocityJitter) {
  json a = bed(), b = bed();
  a["seed"] = 1, b["seed"] = 2;
  const auto pa = initial_particles(parse_scene(a)), pb = initial_particles(parse_scene(b));
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_EQ(pa[10].x, pb[10].x);
  EXPECT_NE(pa[10].vx, pb[10].vx);
}


TEST(TriangularPacking, NeedsOneDiameterAndVerticalWalls) {
  json two = bed();
  two["particles"]["diameter"] = {{"min", 0.9e-3}, {"max", 1.1e-3}};
  EXPECT_NE(test::spec_error_of(two).find("/particles/packing"), std::string::npos) << test::spec_error_of(two);
  json tilted = bed();
  tilted["container"]["wall_tilt_deg"] = 5;
  EXPECT_NE(test::spec_error_of(tilted).find("vertical side walls"), std::string::npos) << test::spec_error_of(tilted);
  json unknown = bed();
  unknown["particles"]["packing"] = "hexagonal";
  EXPECT_NE(test::spec_error_of(unknown).find("/particles/packing"), std::string::npos) << test::spec_error_of(unknown);
}

}  // namespace
}  // namespace shaker
