#include "box2d_backend/container_body.h"

#include <box2d/b2_common.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_polygon_shape.h>

#include "box2d_backend/fixture_tag.h"
#include "scene/side_wall_frame.h"

namespace shaker::box2d {

namespace {

/// A box of half-extents (hx, hy) about (cx, cy), turned by `angle`, whose skinned outline is
/// exactly that box (Box2D units; corners rounded by the skin), with the walls' material and tag.
void add_wall_box(b2Body& body, double hx, double hy, double cx, double cy, double angle, const Box2DPlan& plan,
                  FixtureTag tag) {
  const double skin = b2_polygonRadius;
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(hx - skin), static_cast<float>(hy - skin),
               b2Vec2(static_cast<float>(cx), static_cast<float>(cy)), static_cast<float>(angle));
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

/// The axis-aligned box [x0, x1] x [y0, y1].
void add_box(b2Body& body, double x0, double y0, double x1, double y1, const Box2DPlan& plan, FixtureTag tag) {
  add_wall_box(body, 0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * (x0 + x1), 0.5 * (y0 + y1), 0, plan, tag);
}

/// A side wall as a box of thickness t behind its inner face (frame f, scene/side_wall_frame.h;
/// foot_x in Box2D units): the face runs from the wall's foot, extended down to y = -bottom, up to
/// the height H. A vertical wall is the axis-aligned box.
void add_side_wall(b2Body& body, const SideWallFrame& f, double tilt, double foot_x, double bottom, double H, double t,
                   const Box2DPlan& plan, FixtureTag tag) {
  const bool left = f.nx > 0;
  if (tilt == 0) {
    if (left) add_box(body, foot_x - t, -bottom, foot_x, H, plan, tag);
    else add_box(body, foot_x, -bottom, foot_x + t, H, plan, tag);
    return;
  }
  // Along the face: u from -bottom / cos to H / cos (vertical extent -bottom to H).
  const double u0 = -bottom / f.ty, u1 = H / f.ty, um = 0.5 * (u0 + u1);
  const double cx = foot_x + um * f.tx - 0.5 * t * f.nx, cy = um * f.ty - 0.5 * t * f.ny;
  add_wall_box(body, 0.5 * t, 0.5 * (u1 - u0), cx, cy, left ? tilt : -tilt, plan, tag);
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
  if (c.left)
    add_side_wall(*body_, side_wall_frame(c, true), c.tilt_left, 0, wall_bottom, H, t, plan, FixtureTag::LeftWall);
  if (c.right)
    add_side_wall(*body_, side_wall_frame(c, false), c.tilt_right, W, wall_bottom, H, t, plan, FixtureTag::RightWall);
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
