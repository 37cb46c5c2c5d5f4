// The walls' contact surfaces are the nominal faces (floor y = 0, walls x = 0 and x = W): Box2D's
// polygon skin (0.01 units) is compensated by shrinking the boxes. A disc touching a face penetrates
// it by at most the linear slop, like a disc touching a disc.

#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "box2d_scenes.h"

namespace shaker::test::b2d {
namespace {

/// Turning point of a slow disc against a wall: the deepest reach of its surface past the face (m).
double deepest_reach(Wall wall, double speed) {
  const double W = 10 * kD;
  json spec = wall == Wall::Floor  ? one_disc(5 * kD, 0.5 * kD + 1e-7, 0, -speed, 0.5, 0.5, {"floor", "left", "right"})
              : wall == Wall::Left ? one_disc(0.5 * kD + 1e-7, 5 * kD, -speed, 0, 0.5, 0.5, {"floor", "left", "right"})
                                   : one_disc(W - 0.5 * kD - 1e-7, 5 * kD, speed, 0, 0.5, 0.5, {"floor", "left", "right"});
  if (wall != Wall::Floor) spec["gravity"] = 0;
  auto b = make_backend(spec);
  ParticleState s;
  double reach = -INFINITY;
  run_steps(*b, 400, [&] {
    b->read_state(s);
    const double r = 0.5 * s.d[0];
    const double past = wall == Wall::Floor ? r - s.y[0] : wall == Wall::Left ? r - s.x[0] : s.x[0] + r - W;
    reach = std::max(reach, past);
  });
  return reach;
}

TEST(Box2DGeometry, ContactSurfaceIsTheNominalFace) {
  const double h = 2.5e-5;
  for (Wall w : {Wall::Floor, Wall::Left, Wall::Right}) {
    const double v = 0.01;
    const double reach = deepest_reach(w, v);
    std::cout << "[measured] wall " << static_cast<int>(w) << ": deepest reach past the face " << reach / kD
              << " d (one step of travel " << v * h / kD << " d)\n";
    // Without the skin compensation the disc would turn 0.005-0.01 d before the face (reach < 0).
    EXPECT_GE(reach, 0.0);
    // Contact starts at the first overlap and the impact takes one step: reach <= one step of travel
    // (a skin or slop error would show as +-0.005 d).
    EXPECT_LE(reach, 2 * v * h);
  }
}

}  // namespace
}  // namespace shaker::test::b2d
