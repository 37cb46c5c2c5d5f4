#include "box2d_backend/wall_load_recorder.h"

#include <box2d/b2_collision.h>
#include <box2d/b2_fixture.h>

#include "box2d_backend/fixture_tag.h"

namespace shaker::box2d {

namespace {

/// Which wall a contact involves, and whether the particle is fixture B (true) or A.
struct WallSide {
  Wall wall;
  bool particle_is_b;
};

std::optional<WallSide> wall_side(b2Contact& c) {
  if (auto w = wall_of(*c.GetFixtureA())) return WallSide{*w, true};
  if (auto w = wall_of(*c.GetFixtureB())) return WallSide{*w, false};
  return std::nullopt;
}

}  // namespace

void WallLoadRecorder::begin_step() {
  jx_ = {}, jy_ = {}, onsets_ = {};
  solved_this_step_.clear();
}

void WallLoadRecorder::on_begin_contact(b2Contact& c) {
  if (auto ws = wall_side(c)) ++onsets_[static_cast<int>(ws->wall)];
}

void WallLoadRecorder::on_post_solve(b2Contact& c, const b2ContactImpulse& impulse) {
  auto ws = wall_side(c);
  if (!ws) return;
  ++post_solve_calls_;
  if (!solved_this_step_.insert(&c).second) ++toi_repeat_calls_;
  b2WorldManifold wm;
  c.GetWorldManifold(&wm);
  const double nx = wm.normal.x, ny = wm.normal.y;
  const double tx = ny, ty = -nx;  // b2Cross(n, 1)
  double jx = 0, jy = 0;
  for (int i = 0; i < impulse.count; ++i) {
    const double jn = impulse.normalImpulses[i], jt = impulse.tangentImpulses[i];
    jx += jn * nx + jt * tx;
    jy += jn * ny + jt * ty;
  }
  const double sign = ws->particle_is_b ? 1.0 : -1.0;
  jx_[static_cast<int>(ws->wall)] += sign * jx;
  jy_[static_cast<int>(ws->wall)] += sign * jy;
}

void WallLoadRecorder::finish_step(const b2Body& container, const UnitScale& units, float h, WallLoads& out) const {
  out.clear();
  for (int w = 0; w < 3; ++w) {
    out.wall[w].fx = units.force_si(jx_[w], static_cast<double>(h));
    out.wall[w].fy = units.force_si(jy_[w], static_cast<double>(h));
    out.wall[w].onsets = onsets_[w];
  }
  // Touching flags are those of this step's narrow phase (and of any TOI update in it): the
  // contacts that were active during the step.
  for (const b2ContactEdge* e = container.GetContactList(); e; e = e->next) {
    b2Contact& c = *e->contact;
    if (!c.IsTouching() || !c.IsEnabled()) continue;
    if (auto ws = wall_side(c)) ++out.wall[static_cast<int>(ws->wall)].contacts;
  }
}

}  // namespace shaker::box2d
