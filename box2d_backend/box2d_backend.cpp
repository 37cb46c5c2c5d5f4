#include "box2d_backend/box2d_backend.h"

#include "box2d_backend/bare_world.h"

#include "util/state_archive.h"

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include <box2d/b2_contact.h>
#include <box2d/b2_world.h>

#include "box2d_backend/box2d_plan.h"
#include "box2d_backend/contact_listener.h"
#include "box2d_backend/container_body.h"
#include "box2d_backend/failure_check.h"
#include "box2d_backend/fixture_tag.h"
#include "box2d_backend/field_usage.h"
#include "box2d_backend/particle_bodies.h"
#include "box2d_backend/wall_load_recorder.h"
#include "scene/container_motion.h"
#include "scene/packing.h"
#include "scene/side_wall_frame.h"

namespace shaker {

namespace {

using namespace shaker::box2d;
using nlohmann::json;

json ignored_fields_json(const Scene& s) {
  json out = json::object();
  for (const FieldUse& f : classify_fields(s))
    if (!f.used) out[f.pointer] = f.reason;
  return out;
}

json wall_load_definition() {
  return {{"source", "PostSolve impulses of every particle-container contact, TOI sub-steps included"},
          {"frame", "n = world-manifold normal (fixture A to B), t = (n.y, -n.x); impulse on B = jn n + jt t"},
          {"force", "sum of impulses on the particles per wall / dt: mean force of the wall ON the particles, lab axes"},
          {"contacts", "touching particle-wall contacts of the step (narrow phase at the step's start, TOI updates)"},
          {"onsets", "BeginContact calls for particle-wall contacts during the step"}};
}

std::string overlap_rule(double max_fraction, long interval) {
  return "deepest contact penetration (manifold separation) / smaller disc diameter > " + std::to_string(max_fraction) +
         ", every " + std::to_string(interval) + " steps";
}

class Box2DBackend final : public Backend {
 public:
  Box2DBackend(const Scene& s, int threads)
      : plan_(plan_box2d(s)),
        motion_(s.vibration),
        check_(s),
        world_(make_box2d_world(plan_)),
        container_(*world_, s, plan_),  // the container is created first, then the particles
        particles_(create_particle_bodies(*world_, s, initial_particles(s), plan_)),
        threads_requested_(threads),
        ignored_(ignored_fields_json(s)),
        max_overlap_(s.box2d.max_overlap_fraction),
        overlap_interval_(s.box2d.overlap_check_interval),
        left_frame_(side_wall_frame(s.container, Wall::Left)),
        right_frame_(side_wall_frame(s.container, Wall::Right)) {
    update_listener();
  }

  std::string name() const override { return "box2d"; }
  double dt() const override { return plan_.dt; }
  double time() const override { return static_cast<double>(steps_) * plan_.dt; }
  long steps_taken() const override { return steps_; }
  void start_vibration() override { motion_.start(time()); }

  void step() override {
    if (recording_) recorder_.begin_step();
    container_.drive_to(motion_.y(static_cast<double>(steps_ + 1) * plan_.dt), plan_.h);
    world_->Step(plan_.h, plan_.velocity_iterations, plan_.position_iterations);
    ++steps_;
    if (recording_ && container_.present()) recorder_.finish_step(*container_.body(), plan_.units, plan_.h, loads_);
    if (!failure_) check_particles();
    if (!failure_ && steps_ % overlap_interval_ == 0) check_overlaps();
  }

  const NumericalFailure* failure() const override { return failure_ ? &*failure_ : nullptr; }

  void read_state(ParticleState& out) const override {
    const UnitScale& u = plan_.units;
    out.resize(particles_.size());
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      const b2Body& b = *particles_.body[i];
      out.x[i] = u.length_si(b.GetPosition().x);
      out.y[i] = u.length_si(b.GetPosition().y);
      out.vx[i] = u.velocity_si(b.GetLinearVelocity().x);
      out.vy[i] = u.velocity_si(b.GetLinearVelocity().y);
      out.omega[i] = u.angular_velocity_si(b.GetAngularVelocity());
      out.d[i] = particles_.d[i];
      out.m[i] = particles_.m[i];
    }
    out.wall_tangential.assign(report_wt_ ? particles_.size() : 0, 0.0);
    if (report_wt_ && container_.present()) add_wall_tangential(out.wall_tangential);
  }

  bool report_wall_tangential(bool on) override {
    report_wt_ = on;
    return true;
  }

  ContainerState container() const override { return {container_.y(), container_.vy()}; }

  void record_wall_loads(bool on) override {
    recording_ = on;
    loads_.clear();
    update_listener();
  }
  const WallLoads& wall_loads() const override { return loads_; }

  json active() const override {
    json j = plan_.to_json();
    j["backend"] = "box2d";
    j["contact_listener"] = {
        {"registered", listener_.active()},
        {"material_override", plan_.materials.needs_override()},
        {"wall_loads", recording_},
        {"why", listener_.active() ? "registered for the parts marked true"
                                   : "not needed: fixture mixing gives the pair values and no wall loads are recorded"}};
    j["wall_loads"] = wall_load_definition();
    j["wall_loads"]["post_solve_calls"] = recorder_.post_solve_calls();
    j["wall_loads"]["toi_repeat_calls"] = recorder_.toi_repeat_calls();
    j["container"]["reported_vy"] = "the velocity the kinematic body moved with over the last step";
    j["threads"] = {{"requested", threads_requested_}, {"used", 1}, {"why", "Box2D 2.4.1 is single-threaded"}};
    j["failure_check"] = check_.to_json();
    j["failure_check"]["overlap"] = overlap_rule(max_overlap_, overlap_interval_);
    j["ignored_fields"] = ignored_;
    j["steps_taken"] = steps_;
    return j;
  }

  /// The bodies' own floats (pose and velocity in Box2D's units), the container's and the clock.
  /// Box2D 2.4 keeps its contacts (their warm-start impulses and order) and its broad-phase tree
  /// inside the world with no way to set them: a restored world makes them afresh, so the continued
  /// run starts from the same bodies but is not the same bits as the uninterrupted one.
  json save_state() const override {
    StateArchive a;
    json key = box2d_key();
    a("key", key);
    std::vector<float> x, y, angle, vx, vy, w;
    for (const b2Body* b : particles_.body) {
      x.push_back(b->GetPosition().x), y.push_back(b->GetPosition().y), angle.push_back(b->GetAngle());
      vx.push_back(b->GetLinearVelocity().x), vy.push_back(b->GetLinearVelocity().y), w.push_back(b->GetAngularVelocity());
    }
    a("x", x), a("y", y), a("angle", angle), a("vx", vx), a("vy", vy), a("w", w);
    std::vector<float> c;
    if (const b2Body* b = container_.body())
      c = {b->GetPosition().x, b->GetPosition().y, b->GetLinearVelocity().x, b->GetLinearVelocity().y};
    a("container", c);
    long steps = steps_;
    a("steps", steps);
    ContainerMotion clock = motion_;
    a.nest("container_clock", [&](StateArchive& s) { clock.persist(s); });
    return a.take();
  }

  RestoreOutcome restore_state(const json& saved) override {
    const std::string afresh = "Box2D's contact cache (warm-start impulses, contact order) and broad-phase tree are made afresh";
    if (!saved.is_object() || !saved.contains("key")) return {false, "the state holds no Box2D section: the bodies start from its particles; " + afresh};
    if (saved["key"] != box2d_key())
      return {false, "the state was saved by Box2D for another scene (plan or particle count): the bodies start from its particles; " + afresh};
    StateArchive a(saved, "Box2D backend state");
    std::vector<float> x, y, angle, vx, vy, w, c;
    a("x", x), a("y", y), a("angle", angle), a("vx", vx), a("vy", vy), a("w", w), a("container", c);
    a("steps", steps_);
    a.nest("container_clock", [&](StateArchive& s) { motion_.persist(s); });
    for (const auto* v : {&x, &y, &angle, &vx, &vy, &w})
      if (v->size() != particles_.size()) throw StateError("Box2D backend state: a body array of the wrong length");
    if (!c.empty() && c.size() != 4) throw StateError("Box2D backend state: the container's state has the wrong length");
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      b2Body* b = particles_.body[i];
      b->SetTransform(b2Vec2(x[i], y[i]), angle[i]);
      b->SetLinearVelocity(b2Vec2(vx[i], vy[i]));
      b->SetAngularVelocity(w[i]);
    }
    if (b2Body* b = container_.body(); b && c.size() == 4) {
      b->SetTransform(b2Vec2(c[0], c[1]), b->GetAngle());
      b->SetLinearVelocity(b2Vec2(c[2], c[3]));
    }
    return {false, "the bodies, the container and the clock are Box2D's own floats; " + afresh +
                       ", so the continued run is not the same bits as an uninterrupted one"};
  }

  long contact_count() const override {
    long n = 0;
    for (const b2Contact* c = world_->GetContactList(); c; c = c->GetNext())
      if (c->IsTouching()) ++n;
    return n;
  }

 private:
  /// Each disc's side-wall force along the wall (N, up positive), from the impulses the last step's
  /// solver left in the contact manifolds (Box2D keeps them for warm starting).
  void add_wall_tangential(std::vector<double>& out) const {
    const UnitScale& u = plan_.units;
    for (const b2ContactEdge* e = container_.body()->GetContactList(); e; e = e->next) {
      b2Contact& c = *e->contact;
      if (!c.IsTouching() || !c.IsEnabled()) continue;
      const auto wa = wall_of(*c.GetFixtureA()), wb = wall_of(*c.GetFixtureB());
      const std::optional<Wall> wall = wa ? wa : wb;
      if (!wall || *wall == Wall::Floor) continue;
      const b2Fixture* particle = wa ? c.GetFixtureB() : c.GetFixtureA();
      const auto i = static_cast<std::size_t>(const_cast<b2Body*>(particle->GetBody())->GetUserData().pointer);
      if (i >= out.size()) continue;
      b2WorldManifold wm;
      c.GetWorldManifold(&wm);
      const b2Manifold* m = c.GetManifold();
      double jx = 0, jy = 0;
      for (int k = 0; k < m->pointCount; ++k) {
        const double jn = m->points[k].normalImpulse, jt = m->points[k].tangentImpulse;
        jx += jn * wm.normal.x + jt * wm.normal.y;   // tangent b2Cross(n, 1) = (n_y, -n_x)
        jy += jn * wm.normal.y - jt * wm.normal.x;
      }
      const double sign = wa ? 1.0 : -1.0;  // the normal points from A to B: the impulse on B
      const SideWallFrame& f = *wall == Wall::Left ? left_frame_ : right_frame_;
      out[i] += u.force_si(sign * (jx * f.tx + jy * f.ty), static_cast<double>(plan_.h));
    }
  }

  json box2d_key() const {
    return json{{"particles", particles_.size()}, {"plan", plan_.to_json().dump()}};
  }

  void update_listener() {
    listener_.set_material_override(plan_.materials.needs_override() ? &plan_.materials : nullptr);
    listener_.set_wall_load_recorder(recording_ ? &recorder_ : nullptr);
    // A plain b2ContactListener is Box2D's own no-op default: registering it = no listener.
    world_->SetContactListener(listener_.active() ? static_cast<b2ContactListener*>(&listener_) : &no_listener_);
  }

  void check_particles() {
    const UnitScale& u = plan_.units;
    const double y_c = container_.y();
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      const b2Body& b = *particles_.body[i];
      const b2Vec2 p = b.GetPosition(), v = b.GetLinearVelocity();
      auto f = check_.check(steps_, static_cast<int>(i), u.length_si(p.x), u.length_si(p.y), u.velocity_si(v.x),
                            u.velocity_si(v.y), u.angular_velocity_si(b.GetAngularVelocity()), y_c);
      if (f) {
        failure_ = std::move(f);
        return;
      }
    }
  }

  /// Rigid contacts should not interpenetrate beyond Box2D's slop; a deep penetration means the
  /// solver did not converge (too coarse a step, too deep a stack, too large a mass ratio) and the
  /// bed's packing and forces are wrong although the run looks fine. Scanned from the contact
  /// manifolds every overlap_check_interval steps (found by the stability map, docs/stability.md).
  void check_overlaps() {
    double worst = 0;
    int worst_i = -1;
    for (b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) {
      if (!c->IsTouching()) continue;
      const b2Manifold* m = c->GetManifold();
      if (m->pointCount == 0) continue;
      b2WorldManifold wm;
      c->GetWorldManifold(&wm);
      double sep = 0;
      for (int k = 0; k < m->pointCount; ++k) sep = std::min(sep, static_cast<double>(wm.separations[k]));
      if (sep >= 0) continue;
      // The smaller disc diameter of the pair (walls are boxes, not discs).
      double d = INFINITY;
      int who = -1;
      for (const b2Fixture* f : {c->GetFixtureA(), c->GetFixtureB()})
        if (f->GetShape()->GetType() == b2Shape::e_circle) {
          double df = 2 * plan_.units.length_si(f->GetShape()->m_radius);
          if (df < d) d = df, who = static_cast<int>(const_cast<b2Body*>(f->GetBody())->GetUserData().pointer);  // 2.4.1: no const accessor
        }
      if (!std::isfinite(d)) continue;
      const double frac = -plan_.units.length_si(sep) / d;
      if (frac > worst) worst = frac, worst_i = who;
    }
    if (worst > max_overlap_) {
      std::ostringstream msg;
      msg << "box2d: contact penetration " << worst << " of the smaller diameter exceeds box2d.max_overlap_fraction = "
          << max_overlap_ << " (solver not converged: raise box2d.steps_per_cycle or the iterations)";
      failure_ = NumericalFailure{"overlap", steps_, worst_i, worst, msg.str()};
    }
  }

  Box2DPlan plan_;
  ContainerMotion motion_;
  FailureCheck check_;
  // The listeners are declared before the world so that they outlive it.
  WallLoadRecorder recorder_;
  ContactListener listener_;
  b2ContactListener no_listener_;
  std::unique_ptr<b2World> world_;
  ContainerBody container_;
  ParticleBodies particles_;
  bool recording_ = false;
  WallLoads loads_;
  std::optional<NumericalFailure> failure_;
  long steps_ = 0;
  int threads_requested_ = 1;
  json ignored_;
  double max_overlap_;       // box2d.max_overlap_fraction
  long overlap_interval_;    // box2d.overlap_check_interval
  bool report_wt_ = false;   // read_state fills wall_tangential
  SideWallFrame left_frame_, right_frame_;
};

}  // namespace

std::unique_ptr<Backend> create_box2d_backend(const Scene& scene, int threads) {
  return std::make_unique<Box2DBackend>(scene, threads);
}

json describe_box2d(const Scene& scene) {
  Box2DPlan plan = plan_box2d(scene);
  json j = plan.to_json();
  j["backend"] = "box2d";
  j["contact_listener"] = {
      {"material_override", plan.materials.needs_override()},
      {"registered_at_start", plan.materials.needs_override()},
      {"wall_loads", "the listener is registered while an observer records wall loads"}};
  j["wall_loads"] = wall_load_definition();
  j["threads"] = {{"used", 1}, {"why", "Box2D 2.4.1 is single-threaded"}};
  j["failure_check"] = FailureCheck(scene).to_json();
  j["failure_check"]["overlap"] = overlap_rule(scene.box2d.max_overlap_fraction, scene.box2d.overlap_check_interval);
  j["ignored_fields"] = ignored_fields_json(scene);
  return j;
}

std::vector<std::string> box2d_ignored_fields(const Scene& scene) {
  std::vector<std::string> out;
  for (const FieldUse& f : classify_fields(scene))
    if (!f.used) out.push_back(f.pointer);
  return out;
}

std::vector<std::string> box2d_used_fields(const Scene& scene) {
  std::vector<std::string> out;
  for (const FieldUse& f : classify_fields(scene))
    if (f.used) out.push_back(f.pointer);
  return out;
}

}  // namespace shaker
