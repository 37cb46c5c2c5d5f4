#include "box2d_backend/failure_check.h"

#include <cmath>
#include <string>

namespace shaker::box2d {

FailureCheck::FailureCheck(const Scene& s) {
  const ContainerSpec& c = s.container;
  floor_ = c.present && c.floor;
  left_ = c.present && c.left;
  right_ = c.present && c.right;
  width_ = c.width;
  margin_ = s.particles.d_max;
  left_frame_ = side_wall_frame(c, Wall::Left), right_frame_ = side_wall_frame(c, Wall::Right);
}

std::optional<NumericalFailure> FailureCheck::check(long step, int particle, double x, double y, double vx,
                                                    double vy, double omega, double y_container) const {
  auto fail = [&](const char* kind, double value, std::string what) {
    return NumericalFailure{kind, step, particle, value, "box2d: particle " + std::to_string(particle) + " " + what};
  };
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(vx) || !std::isfinite(vy) || !std::isfinite(omega))
    return fail("nan", NAN, "has a non-finite position or velocity");
  // Distances from the faces, so a leaning wall is judged along its own normal (for a vertical
  // wall: x < -margin, x > W + margin).
  const double h = y - y_container;
  if (left_ && left_frame_.distance(x, h) < -margin_)
    return fail("escape", x, "is beyond the left wall (x = " + std::to_string(x) + " m)");
  if (right_ && right_frame_.distance(x, h) < -margin_)
    return fail("escape", x, "is beyond the right wall (x = " + std::to_string(x) + " m)");
  if (floor_ && y - y_container < -margin_)
    return fail("escape", y - y_container,
                "is below the floor (y - y_floor = " + std::to_string(y - y_container) + " m)");
  return std::nullopt;
}

nlohmann::json FailureCheck::to_json() const {
  return {{"nan", "non-finite position, velocity or angular velocity of any particle, every step"},
          {"escape", "centre more than d_max beyond an existing wall face or below the floor face, every step"},
          {"margin_m", margin_}};
}

}  // namespace shaker::box2d
