#include "box2d_backend/particle_bodies.h"

#include <box2d/b2_circle_shape.h>
#include <box2d/b2_fixture.h>

#include "box2d_backend/fixture_tag.h"
#include "contact/linear_contact.h"

namespace shaker::box2d {

ParticleBodies create_particle_bodies(b2World& world, const Scene& s, const std::vector<ParticleInit>& initial,
                                      const Box2DPlan& plan) {
  const UnitScale& u = plan.units;
  // I = m d^2 / 10 is the solid sphere's (2/5) m r^2; a disc's is (1/2) m r^2 = m d^2 / 8.
  const double inertia_factor = s.particles.inertia == Inertia::Disc ? 1.0 / 8.0 : 1.0 / 10.0;
  ParticleBodies out;
  out.body.reserve(initial.size());
  out.d.reserve(initial.size());
  out.m.reserve(initial.size());
  for (const ParticleInit& p : initial) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = u.point(p.x, p.y);
    bd.linearVelocity = u.velocity(p.vx, p.vy);
    bd.angularVelocity = static_cast<float>(u.angular_velocity(p.omega));
    bd.allowSleep = false;
    bd.awake = true;
    bd.bullet = false;
    bd.userData.pointer = out.body.size();  // the particle's index, for failure messages
    b2Body* body = world.CreateBody(&bd);

    b2CircleShape circle;
    circle.m_radius = static_cast<float>(u.length(0.5 * p.d));
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = 0;  // mass comes from SetMassData below
    fd.friction = plan.materials.particle.friction;
    fd.restitution = plan.materials.particle.restitution;
    fd.restitutionThreshold = static_cast<float>(u.velocity(plan.restitution_threshold));
    b2Fixture* f = body->CreateFixture(&fd);
    tag_fixture(*f, FixtureTag::Particle);

    const double m = sphere_mass(s.particles.density, p.d);
    b2MassData md;
    md.mass = static_cast<float>(u.mass(m));
    md.center.SetZero();
    md.I = static_cast<float>(u.inertia(inertia_factor * m * p.d * p.d));
    body->SetMassData(&md);

    out.body.push_back(body);
    out.d.push_back(p.d);
    out.m.push_back(m);
  }
  return out;
}

}  // namespace shaker::box2d
