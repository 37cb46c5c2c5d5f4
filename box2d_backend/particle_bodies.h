#pragma once
// The particles as dynamic Box2D circle bodies, created in spawn order (index = spawn index).

#include <vector>

#include <box2d/b2_body.h>
#include <box2d/b2_world.h>

#include "box2d_backend/box2d_plan.h"
#include "scene/scene.h"

namespace shaker::box2d {

struct ParticleBodies {
  std::vector<b2Body*> body;  ///< owned by the world
  std::vector<double> d;      ///< diameter (m)
  std::vector<double> m;      ///< mass (kg), solid sphere rho pi d^3 / 6
  std::size_t size() const { return body.size(); }
};

/// One circle body per particle of `initial` (container frame = lab frame at t = 0). Mass and
/// inertia are set with SetMassData after CreateFixture (a later density > 0 fixture would reset
/// them; fixtures here have density 0). Sleeping off, not bullets (disc-container CCD is on anyway).
ParticleBodies create_particle_bodies(b2World& world, const Scene& scene, const std::vector<ParticleInit>& initial,
                                      const Box2DPlan& plan);

}  // namespace shaker::box2d
