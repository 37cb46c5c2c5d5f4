#pragma once
// The container as ONE kinematic Box2D body: a box fixture for the floor and one per side wall,
// moved vertically by setting its velocity each step.
//
// Geometry (container frame = lab frame at t = 0): floor face at y = 0, left wall inner face at
// x = 0, right at x = W, walls wall_height tall above the floor face, thickness t. The floor spans
// x in [-t, W + t] (under the walls) and the walls reach down to y = -t when there is a floor, so
// the corners are closed. A leaning side wall (scene/side_wall_frame.h) is the same box turned
// about the wall's foot, its face reaching from the top down to y = -t, so it meets the floor box. Box2D rounds every polygon by a skin (b2_polygonRadius, 0.01 units); the
// boxes are shrunk by that skin so that the contact surface is the nominal face and a disc resting on
// a wall penetrates it by the linear slop, exactly as a disc resting on a disc does.

#include <box2d/b2_body.h>
#include <box2d/b2_world.h>

#include "box2d_backend/box2d_plan.h"
#include "scene/scene.h"

namespace shaker::box2d {

class ContainerBody {
 public:
  /// Creates the body (nothing when the scene has no container). Fixtures are tagged (fixture_tag.h).
  ContainerBody(b2World& world, const Scene& scene, const Box2DPlan& plan);

  bool present() const { return body_ != nullptr; }
  /// Sets the velocity that brings the body exactly to y_target_m (SI) after one step of h seconds:
  /// v = (y_target - y_body) / h. The position is integrated as y += h v in float, so using the
  /// exact difference (not the analytic derivative) leaves only float rounding, no drift.
  void drive_to(double y_target_m, float h);
  double y() const;   ///< m, the displacement of the floor face
  double vy() const;  ///< m/s, the velocity the body moved with over the last step
  const b2Body* body() const { return body_; }
  b2Body* body() { return body_; }  ///< for a restart only: the body's pose and velocity

 private:
  b2Body* body_ = nullptr;
  UnitScale units_;
};

}  // namespace shaker::box2d
