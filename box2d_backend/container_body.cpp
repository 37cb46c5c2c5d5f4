#include "box2d_backend/container_body.h"

#include <cmath>

#include <box2d/b2_common.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_polygon_shape.h>

#include "box2d_backend/fixture_tag.h"

namespace shaker::box2d {

namespace {

/// A box whose skinned outline is exactly [x0, x1] x [y0, y1] (Box2D units; corners rounded by the skin).
void add_box(b2Body& body, double x0, double y0, double x1, double y1, const Box2DPlan& plan, FixtureTag tag) {
  const double skin = b2_polygonRadius;
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(0.5 * (x1 - x0) - skin), static_cast<float>(0.5 * (y1 - y0) - skin),
               b2Vec2(static_cast<float>(0.5 * (x0 + x1)), static_cast<float>(0.5 * (y0 + y1))), 0.0f);
  // SetAsBox sets m_radius = b2_polygonRadius; stated here because the shrink above relies on it.
  box.m_radius = b2_polygonRadius;
  b2FixtureDef fd;
  fd.shape = &box;
  fd.density = 0;
  fd.friction = plan.materials.wall.friction;
  fd.restitution = plan.materials.wall.restitution;
  fd.restitutionThreshold = static_cast<float>(plan.units.velocity(plan.restitution_threshold));
  b2Fixture* f = body.CreateFixture(&fd);
  tag_fixture(*f, tag);
}

/// A side wall leaning by `tilt` (positive outward) as a box of thickness t behind its inner face:
/// the face runs from the wall's foot (foot_x, 0), extended down to y = -bottom, up to the height
/// H. With tilt 0 this is the axis-aligned box of the vertical wall.
void add_leaning_wall(b2Body& body, double foot_x, double tilt, bool left, double bottom, double H, double t,
                      const Box2DPlan& plan, FixtureTag tag) {
  if (tilt == 0) {
    if (left) add_box(body, foot_x - t, -bottom, foot_x, H, plan, tag);
    else add_box(body, foot_x, -bottom, foot_x + t, H, plan, tag);
    return;
  }
  const double skin = b2_polygonRadius, c = std::cos(tilt), s = std::sin(tilt);
  // Along the face: u from -bottom / c to H / c (vertical extent -bottom to H).
  const double u0 = -bottom / c, u1 = H / c, um = 0.5 * (u0 + u1);
  const double tx = left ? -s : s, ty = c;      // up the wall
  const double nx = left ? c : -c, ny = s;      // inward normal
  const double cx = foot_x + um * tx - 0.5 * t * nx, cy = um * ty - 0.5 * t * ny;
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(0.5 * t - skin), static_cast<float>(0.5 * (u1 - u0) - skin),
               b2Vec2(static_cast<float>(cx), static_cast<float>(cy)), static_cast<float>(left ? tilt : -tilt));
  box.m_radius = b2_polygonRadius;
  b2FixtureDef fd;
  fd.shape = &box;
  fd.density = 0;
  fd.friction = plan.materials.wall.friction;
  fd.restitution = plan.materials.wall.restitution;
  fd.restitutionThreshold = static_cast<float>(plan.units.velocity(plan.restitution_threshold));
  b2Fixture* f = body.CreateFixture(&fd);
  tag_fixture(*f, tag);
}

}  // namespace

ContainerBody::ContainerBody(b2World& world, const Scene& s, const Box2DPlan& plan) : units_(plan.units) {
  const ContainerSpec& c = s.container;
  if (!c.present) return;
  b2BodyDef bd;
  bd.type = b2_kinematicBody;
  bd.position.Set(0, 0);
  bd.allowSleep = false;
  bd.awake = true;
  body_ = world.CreateBody(&bd);

  const UnitScale& u = plan.units;
  const double W = u.length(c.width), H = u.length(c.wall_height), t = u.length(plan.wall_thickness);
  // Creation order is fixed (floor, left, right): Box2D's results depend on it (determinism).
  if (c.floor) add_box(*body_, -t, -t, W + t, 0, plan, FixtureTag::Floor);
  const double wall_bottom = c.floor ? t : 0;  // below the floor face, closing the corners
  if (c.left) add_leaning_wall(*body_, 0, c.tilt_left, true, wall_bottom, H, t, plan, FixtureTag::LeftWall);
  if (c.right) add_leaning_wall(*body_, W, c.tilt_right, false, wall_bottom, H, t, plan, FixtureTag::RightWall);
}

void ContainerBody::drive_to(double y_target_m, float h) {
  if (!body_) return;
  const double y_body = body_->GetPosition().y;
  const double v = (units_.length(y_target_m) - y_body) / static_cast<double>(h);
  body_->SetLinearVelocity(b2Vec2(0.0f, static_cast<float>(v)));
}

double ContainerBody::y() const { return body_ ? units_.length_si(body_->GetPosition().y) : 0.0; }
double ContainerBody::vy() const { return body_ ? units_.velocity_si(body_->GetLinearVelocity().y) : 0.0; }

}  // namespace shaker::box2d
