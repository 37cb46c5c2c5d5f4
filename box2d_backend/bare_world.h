#pragma once
// The world the Box2D backend steps, made by the same code (plan, world settings, container,
// bodies) but with nothing of the adapter around it: no contact listener, no wall-load recorder,
// no failure checks, no state read back. Stepping it is what Box2D itself costs; the adapter's
// overhead is the difference (tests/bench/box2d_adapter_bench.cpp).

#include <memory>
#include <vector>

#include <box2d/b2_world.h>

#include "box2d_backend/box2d_plan.h"
#include "box2d_backend/container_body.h"
#include "box2d_backend/particle_bodies.h"
#include "scene/container_motion.h"
#include "scene/scene.h"

namespace shaker::box2d {

/// Box2D's world with the backend's settings (sleeping off, warm starting, CCD, no sub-stepping).
std::unique_ptr<b2World> make_box2d_world(const Box2DPlan& plan);

class BareWorld {
 public:
  BareWorld(const Scene& scene, const std::vector<ParticleInit>& initial);
  void start_vibration() { motion_.start(static_cast<double>(steps_) * plan_.dt); }
  /// The container driven to its next position, then one b2World::Step.
  void step();
  std::size_t particles() const { return particles_.size(); }

 private:
  Box2DPlan plan_;
  ContainerMotion motion_;
  std::unique_ptr<b2World> world_;
  ContainerBody container_;
  ParticleBodies particles_;
  long steps_ = 0;
};

}  // namespace shaker::box2d
