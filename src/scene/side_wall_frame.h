#pragma once
// A side wall's frame: the wall through a floor end that leans by theta from the vertical
// (positive outward). Shared by both backends and the observers, so that a wall's normal, its
// upward tangent and the container's width at a height are written once.
//
// Left wall (through x = 0): inward normal n = (cos theta, sin theta), upward tangent
// t = (-sin theta, cos theta). Right wall (through x = W): n = (-cos theta, sin theta),
// t = (sin theta, cos theta). With theta = 0 every product below reduces exactly (x * 1 + y * 0)
// to the vertical wall's, so a vertical container gives the same bits either way.

#include <cmath>

#include "scene/scene.h"

namespace shaker {

struct SideWallFrame {
  double nx = 1, ny = 0;  ///< inward unit normal
  double tx = 0, ty = 1;  ///< unit tangent along the wall, pointing up
  double x0 = 0;          ///< x of the wall's foot (on the floor's line)

  /// Signed distance of the point (x, y) from the wall's face, positive inside; y above the floor.
  double distance(double x, double y) const { return (x - x0) * nx + y * ny; }
  /// The normal component of a load (fx, fy) on the bed (positive: pushes the bed inward).
  double normal(double fx, double fy) const { return fx * nx + fy * ny; }
  /// The component along the wall, positive up the wall (fy for a vertical wall: Fig. 4's tangential force).
  double along(double fx, double fy) const { return fx * tx + fy * ty; }
};

inline SideWallFrame side_wall_frame(const ContainerSpec& c, bool left) {
  SideWallFrame f;
  const double th = left ? c.tilt_left : c.tilt_right, co = std::cos(th), si = std::sin(th);
  f.nx = left ? co : -co, f.ny = si;
  f.tx = left ? -si : si, f.ty = co;
  f.x0 = left ? 0.0 : c.width;
  return f;
}

/// x of the left and right wall faces at height y above the floor.
inline double left_face_x(const ContainerSpec& c, double y) { return -y * std::tan(c.tilt_left); }
inline double right_face_x(const ContainerSpec& c, double y) { return c.width + y * std::tan(c.tilt_right); }
/// The container's inner width at height y above the floor (negative above the walls' meeting point).
inline double width_at(const ContainerSpec& c, double y) { return right_face_x(c, y) - left_face_x(c, y); }

}  // namespace shaker
