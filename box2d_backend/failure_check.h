#pragma once
// Run-time failure detection for the Box2D backend. Box2D rarely explodes, but a run must never
// fail silently: a non-finite particle state is kind "nan"; a particle whose centre is more than
// d_max beyond the inner face of a wall that exists (through it, or over its top and out), or more
// than d_max below the floor face, has left the container: kind "escape". Sides without a wall are
// open and not checked; a scene without a container is checked for "nan" only.

#include <optional>

#include <nlohmann/json.hpp>

#include "backend/backend.h"
#include "scene/scene.h"
#include "backend/side_wall_frame.h"

namespace shaker::box2d {

class FailureCheck {
 public:
  explicit FailureCheck(const Scene& scene);

  /// One particle's state (SI, lab frame) at step `step`; y_container = the floor's displacement (m).
  std::optional<NumericalFailure> check(long step, int particle, double x, double y, double vx, double vy,
                                        double omega, double y_container) const;
  nlohmann::json to_json() const;

 private:
  bool floor_ = false, left_ = false, right_ = false;
  double width_ = 0, margin_ = 0;
  SideWallFrame left_frame_, right_frame_;
};

}  // namespace shaker::box2d
