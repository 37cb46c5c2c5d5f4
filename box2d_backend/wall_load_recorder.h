#pragma once
// Wall loads from Box2D's contact impulses.
//
// PostSolve gives, per contact and solve, the accumulated impulse of that solve (warm start
// included) - exactly what changed the velocities. For every particle-container contact the
// impulse on the particle is summed per wall:
//   n = world-manifold normal (points from fixture A to fixture B), t = b2Cross(n, 1) = (n.y, -n.x),
//   impulse on B = +(jn n + jt t), on A the opposite.
// Circle-vs-polygon contacts have the container as A, but the sign is taken from the tags, not
// assumed. PostSolve also runs for TOI sub-steps; those impulses are real and are added (a second
// call for the same contact in a step is counted, for the report). Force = impulse sum / h, the
// mean force of the wall ON the particles over the step, lab axes (shaker::WallLoads).
// Position correction moves bodies without impulses, so it carries no load (by construction).

#include <array>
#include <unordered_set>

#include <box2d/b2_body.h>
#include <box2d/b2_contact.h>
#include <box2d/b2_world_callbacks.h>

#include "backend/wall_loads.h"
#include "box2d_backend/unit_scale.h"

namespace shaker::box2d {

class WallLoadRecorder {
 public:
  void begin_step();
  /// BeginContact: a particle-wall contact starts touching (an onset).
  void on_begin_contact(b2Contact& c);
  void on_post_solve(b2Contact& c, const b2ContactImpulse& impulse);
  /// Converts the step's impulse sums to SI forces and counts the container's touching contacts.
  void finish_step(const b2Body& container, const UnitScale& units, float h, WallLoads& out) const;

  long toi_repeat_calls() const { return toi_repeat_calls_; }  ///< PostSolve calls after the first, same step
  long post_solve_calls() const { return post_solve_calls_; }  ///< particle-wall PostSolve calls in total

 private:
  std::array<double, 3> jx_{}, jy_{};  ///< impulse on the particles per wall (Box2D units)
  std::array<int, 3> onsets_{};
  std::unordered_set<const b2Contact*> solved_this_step_;
  long toi_repeat_calls_ = 0, post_solve_calls_ = 0;
};

}  // namespace shaker::box2d
