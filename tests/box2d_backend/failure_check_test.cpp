// A numerical failure is reported, not silent: non-finite states ("nan") and particles that left
// the container ("escape").

#include <cmath>

#include <gtest/gtest.h>

#include "box2d_backend/failure_check.h"
#include "box2d_scenes.h"

namespace shaker::test::b2d {
namespace {

TEST(Box2DFailure, NonFiniteStateIsNan) {
  box2d::FailureCheck check(parse_scene(one_disc(5 * kD, 5 * kD, 0, 0, 0.8, 0.5, {"floor", "left", "right"})));
  EXPECT_FALSE(check.check(1, 0, 5e-3, 5e-3, 0, 0, 0, 0));
  auto f = check.check(7, 3, 5e-3, NAN, 0, 0, 0, 0);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->kind, "nan");
  EXPECT_EQ(f->step, 7);
  EXPECT_EQ(f->particle, 3);
  EXPECT_EQ(check.check(1, 0, 5e-3, 5e-3, INFINITY, 0, 0, 0)->kind, "nan");
  EXPECT_EQ(check.check(1, 0, 5e-3, 5e-3, 0, 0, NAN, 0)->kind, "nan");
}

TEST(Box2DFailure, OutsideAnExistingWallIsEscape) {
  box2d::FailureCheck check(parse_scene(one_disc(5 * kD, 5 * kD, 0, 0, 0.8, 0.5, {"floor", "left", "right"})));
  EXPECT_EQ(check.check(1, 0, -1.2e-3, 5e-3, 0, 0, 0, 0)->kind, "escape");   // through / over the left wall
  EXPECT_EQ(check.check(1, 0, 11.2e-3, 5e-3, 0, 0, 0, 0)->kind, "escape");   // the right wall
  EXPECT_EQ(check.check(1, 0, 5e-3, 0.5e-3, 0, 0, 0, 2e-3)->kind, "escape"); // below the moving floor
  EXPECT_FALSE(check.check(1, 0, 5e-3, 0.5e-3, 0, 0, 0, 1e-3));             // on the moving floor
  // Open sides are not walls: a floor-only container lets particles go sideways.
  box2d::FailureCheck open(parse_scene(one_disc(5 * kD, 5 * kD, 0, 0, 0.8, 0.5, {"floor"})));
  EXPECT_FALSE(open.check(1, 0, -5e-3, 5e-3, 0, 0, 0, 0));
}

TEST(Box2DFailure, ParticleFallingOffAnOpenFloorIsReported) {
  // A floor without side walls: the disc rolls off the edge and falls below the floor level.
  auto b = make_backend(one_disc(9 * kD, 0.5 * kD, 0.3, 0, 0.8, 0.5, {"floor"}));
  bool ok = run_steps(*b, 20000);
  EXPECT_FALSE(ok);
  ASSERT_NE(b->failure(), nullptr);
  EXPECT_EQ(b->failure()->kind, "escape");
  EXPECT_GT(b->failure()->step, 0);
}

}  // namespace
}  // namespace shaker::test::b2d
