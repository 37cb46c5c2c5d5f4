#include "box2d_backend/container_body.h"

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
  const double wall_bottom = c.floor ? -t : 0;
  if (c.left) add_box(*body_, -t, wall_bottom, 0, H, plan, FixtureTag::LeftWall);
  if (c.right) add_box(*body_, W, wall_bottom, W + t, H, plan, FixtureTag::RightWall);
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
