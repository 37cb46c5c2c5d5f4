#include "box2d_backend/bare_world.h"

namespace shaker::box2d {

std::unique_ptr<b2World> make_box2d_world(const Box2DPlan& plan) {
  auto world = std::make_unique<b2World>(b2Vec2(0.0f, static_cast<float>(-plan.units.acceleration(plan.gravity))));
  // Sleeping off: the tolerances are velocity constants in Box2D units (0.01 mm/s here) and the
  // moving kinematic container re-wakes every island anyway (shared notes, section 3).
  world->SetAllowSleeping(false);
  world->SetWarmStarting(true);
  // CCD on (Box2D's default): disc-container TOI is cheap (notes: 1 event in 72000 steps at Gamma 1.61)
  // and bounds the penetration of fast particle-wall impacts.
  world->SetContinuousPhysics(true);
  world->SetSubStepping(false);
  return world;
}

BareWorld::BareWorld(const Scene& scene, const std::vector<ParticleInit>& initial)
    : plan_(plan_box2d(scene)),
      motion_(scene.vibration),
      world_(make_box2d_world(plan_)),
      container_(*world_, scene, plan_),
      particles_(create_particle_bodies(*world_, scene, initial, plan_)) {}

void BareWorld::step() {
  container_.drive_to(motion_.y(static_cast<double>(steps_ + 1) * plan_.dt), plan_.h);
  world_->Step(plan_.h, plan_.velocity_iterations, plan_.position_iterations);
  ++steps_;
}

}  // namespace shaker::box2d
