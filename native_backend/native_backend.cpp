// The native soft-sphere DEM backend: the adapter from the common scene to the hot arrays, and
// the step. Time stepping is velocity Verlet (kick-drift-kick): second order, symplectic for the
// conservative part, one force evaluation per step; the dashpot and the tangential slip use the
// half-step velocity, so the slip integrated into the spring is exactly the displacement of the
// contact point over the step.

#include "native_backend/native_backend.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "contact/contact_law.h"
#include "native_backend/force_pass.h"
#include "native_backend/neighbour_list.h"
#include "native_backend/particle_arrays.h"
#include "native_backend/runtime_guard.h"
#include "scene/container_motion.h"
#include "scene/packing.h"
#include "util/spec_error.h"

namespace shaker {
namespace native {
namespace {

class NativeBackend final : public Backend {
 public:
  NativeBackend(const Scene& s, int threads);

  std::string name() const override { return "native"; }
  double dt() const override { return plan_.dt; }
  double time() const override { return t_; }
  long steps_taken() const override { return steps_; }
  void start_vibration() override { motion_.start(t_); }
  void step() override;
  const NumericalFailure* failure() const override { return failure_ ? &*failure_ : nullptr; }
  void read_state(ParticleState& out) const override;
  ContainerState container() const override { return {motion_.y(t_), motion_.v(t_)}; }
  void record_wall_loads(bool on) override { record_ = on; loads_.clear(); }
  const WallLoads& wall_loads() const override { return loads_; }
  nlohmann::json active() const override;
  long contact_count() const override { return contacts_; }
  long neighbour_rebuilds() const override { return nl_.rebuilds(); }

 private:
  void compute_forces();
  template <NormalRole N, TangentialRole T>
  void dispatch_clamp_record();

  Scene scene_;
  ResolvedContact law_;
  TimeStepPlan plan_;
  ContainerMotion motion_;
  ParticleArrays p_;
  NeighbourList nl_;
  WallContacts wc_;
  WallGeometry g_;
  GuardLimits limits_;
  WallLoads loads_;
  TangentialRole tangential_;   ///< effective role (None when no friction anywhere)
  bool rotation_ = true;        ///< false when nothing can apply a torque
  bool record_ = false;
  int threads_ = 1;
  double t_ = 0;
  long steps_ = 0;
  long contacts_ = 0;
  std::optional<NumericalFailure> failure_;
};

NativeBackend::NativeBackend(const Scene& s, int threads)
    : scene_(s),
      law_(resolve_contact(s)),
      plan_(plan_time_step(s, law_)),
      motion_(s.vibration),
      nl_(s.native.skin_over_d * s.particles.d_mean(), false),
      threads_(std::max(1, threads)) {
  // Leave out what the scene does not need: no history without friction, no rotation without torque.
  tangential_ = law_.model.tangential;
  if (law_.pp.mu == 0 && (law_.pw.mu == 0 || !s.container.present)) tangential_ = TangentialRole::None;
  rotation_ = tangential_ != TangentialRole::None;
  const bool history = tangential_ == TangentialRole::SpringCoulomb || tangential_ == TangentialRole::Mindlin;
  nl_ = NeighbourList(s.native.skin_over_d * s.particles.d_mean(), history);

  check_native_time_step(s);

  auto init = initial_particles(s);
  const std::size_t n = init.size();
  p_.resize(n);
  const double inertia_factor = s.particles.inertia == Inertia::Disc ? 0.125 : 0.1;
  double ke0 = 0, mass = 0, top = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& q = init[i];
    double m = sphere_mass(s.particles.density, q.d);
    p_.x[i] = q.x, p_.y[i] = q.y, p_.vx[i] = q.vx, p_.vy[i] = q.vy, p_.w[i] = q.omega;
    p_.r[i] = 0.5 * q.d, p_.m[i] = m, p_.inv_m[i] = 1 / m, p_.inv_I[i] = 1 / (inertia_factor * m * q.d * q.d);
    ke0 += 0.5 * m * (q.vx * q.vx + q.vy * q.vy) + 0.5 * inertia_factor * m * q.d * q.d * q.omega * q.omega;
    mass += m;
    top = std::max(top, q.y + 0.5 * q.d);
  }
  if (history)
    for (auto& v : wc_.xi) v.assign(n, 0.0);
  wc_.touching.assign(n, 0);
  g_.floor = s.container.present && s.container.floor;
  g_.left = s.container.present && s.container.left;
  g_.right = s.container.present && s.container.right;
  g_.width = s.container.width;
  double aw = s.vibration.amplitude * 2 * M_PI * s.vibration.frequency;
  limits_.max_overlap_fraction = s.native.max_overlap_fraction;
  limits_.ke_factor = s.native.ke_blowup_factor;
  limits_.dt = plan_.dt;
  limits_.energy_scale = ke0 + 0.5 * mass * aw * aw + mass * s.gravity * std::max(top, s.particles.d_mean());
  nl_.build(p_.x, p_.y, p_.r);
  compute_forces();  // forces at t = 0 for the first half kick
}

template <NormalRole N, TangentialRole T>
void NativeBackend::dispatch_clamp_record() {
  double dt = plan_.dt, gr = scene_.gravity;
  if (law_.clamp) {
    if (record_) force_pass<N, T, true, true>(p_, nl_, law_.pp, law_.pw, g_, wc_, dt, gr, loads_, contacts_);
    else force_pass<N, T, true, false>(p_, nl_, law_.pp, law_.pw, g_, wc_, dt, gr, loads_, contacts_);
  } else {
    if (record_) force_pass<N, T, false, true>(p_, nl_, law_.pp, law_.pw, g_, wc_, dt, gr, loads_, contacts_);
    else force_pass<N, T, false, false>(p_, nl_, law_.pp, law_.pw, g_, wc_, dt, gr, loads_, contacts_);
  }
}

void NativeBackend::compute_forces() {
  g_.y_floor = motion_.y(t_);
  g_.v_wall = motion_.v(t_);
  g_.top = g_.y_floor + scene_.container.wall_height;
  loads_.clear();
  // The model is resolved once; this switch picks the instantiation, never per contact.
  const bool hertz = law_.model.normal == NormalRole::Hertz;
  switch (tangential_) {
    case TangentialRole::SpringCoulomb:
      hertz ? dispatch_clamp_record<NormalRole::Hertz, TangentialRole::SpringCoulomb>()
            : dispatch_clamp_record<NormalRole::Linear, TangentialRole::SpringCoulomb>();
      break;
    case TangentialRole::Mindlin:
      hertz ? dispatch_clamp_record<NormalRole::Hertz, TangentialRole::Mindlin>()
            : dispatch_clamp_record<NormalRole::Linear, TangentialRole::Mindlin>();
      break;
    case TangentialRole::ViscousCoulomb:
      hertz ? dispatch_clamp_record<NormalRole::Hertz, TangentialRole::ViscousCoulomb>()
            : dispatch_clamp_record<NormalRole::Linear, TangentialRole::ViscousCoulomb>();
      break;
    case TangentialRole::None:
      hertz ? dispatch_clamp_record<NormalRole::Hertz, TangentialRole::None>()
            : dispatch_clamp_record<NormalRole::Linear, TangentialRole::None>();
      break;
  }
}

void NativeBackend::step() {
  if (failure_) return;
  const double dt = plan_.dt, h = 0.5 * dt;
  const std::size_t n = p_.size();
  double* __restrict x = p_.x.data();
  double* __restrict y = p_.y.data();
  double* __restrict vx = p_.vx.data();
  double* __restrict vy = p_.vy.data();
  double* __restrict w = p_.w.data();
  const double* __restrict fx = p_.fx.data();
  const double* __restrict fy = p_.fy.data();
  const double* __restrict tq = p_.tq.data();
  const double* __restrict im = p_.inv_m.data();
  const double* __restrict iI = p_.inv_I.data();
  // Kick (half step) and drift.
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += h * fx[i] * im[i];
    vy[i] += h * fy[i] * im[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
  }
  if (rotation_)
    for (std::size_t i = 0; i < n; ++i) w[i] += h * tq[i] * iI[i];
  t_ = static_cast<double>(++steps_) * dt;  // from the step count: no accumulated round-off
  if (nl_.needs_rebuild(p_.x, p_.y)) nl_.build(p_.x, p_.y, p_.r);
  compute_forces();
  // Second half kick with the new forces.
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += h * fx[i] * im[i];
    vy[i] += h * fy[i] * im[i];
  }
  if (rotation_)
    for (std::size_t i = 0; i < n; ++i) w[i] += h * tq[i] * iI[i];
  if (steps_ % scene_.native.guard_interval == 0) {
    if (auto f = check_guards(p_, nl_, g_, limits_, steps_)) failure_ = f;
  }
}

void NativeBackend::read_state(ParticleState& out) const {
  out.x = p_.x, out.y = p_.y, out.vx = p_.vx, out.vy = p_.vy, out.omega = p_.w, out.m = p_.m;
  out.d.resize(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) out.d[i] = 2 * p_.r[i];
}

nlohmann::json NativeBackend::active() const {
  const bool history = !nl_.history().empty() || !wc_.xi[0].empty();
  std::size_t bytes = nl_.bytes() + p_.size() * (12 * sizeof(double) + 1);
  for (const auto& v : wc_.xi) bytes += v.capacity() * sizeof(double);
  return {{"contact_model", law_.model.name},
          {"force_kernels", {{"normal", to_string(law_.model.normal)},
                             {"damping", to_string(law_.model.damping)},
                             {"tangential", to_string(tangential_)},
                             {"normal_force_clamped", law_.clamp}}},
          {"tangential_history", history},
          {"rotation", rotation_},
          {"wall_load_recording", record_},
          {"integrator", "velocity Verlet (kick-drift-kick), dashpot and slip at the half-step velocity"},
          {"neighbour_search", {{"method", "cell grid + half Verlet list (CSR)"},
                                {"skin_m", nl_.skin()},
                                {"rebuild_rule", "max displacement > skin/2"},
                                {"rebuilds", nl_.rebuilds()}}},
          {"dt_s", plan_.dt},
          {"steps_per_cycle", plan_.steps_per_cycle},
          {"threads", threads_},
          {"memory_bytes_per_particle", p_.size() ? static_cast<double>(bytes) / static_cast<double>(p_.size()) : 0},
          {"runtime_guard", {{"interval_steps", scene_.native.guard_interval},
                             {"max_overlap_fraction", limits_.max_overlap_fraction},
                             {"ke_blowup_factor", limits_.ke_factor},
                             {"energy_scale_J", limits_.energy_scale}}}};
}

}  // namespace
}  // namespace native

std::unique_ptr<Backend> create_native_backend(const Scene& scene, int threads) {
  return std::make_unique<native::NativeBackend>(scene, threads);
}

nlohmann::json describe_native(const Scene& scene) {
  ResolvedContact law = resolve_contact(scene);
  TimeStepPlan plan = plan_time_step(scene, law);
  return {{"contact_law", law.to_json()},
          {"time_step", {{"dt_requested_s", plan.dt_requested},
                         {"dt_s", plan.dt},
                         {"steps_per_cycle", plan.steps_per_cycle},
                         {"dt_over_contact_time", plan.dt_over_tc},
                         {"dt_stable_s", law.dt_stable},
                         {"stiffest_mode", law.stiffest_mode},
                         {"stable", plan.dt <= law.dt_stable}}},
          {"skin_m", scene.native.skin_over_d * scene.particles.d_mean()}};
}

void check_native_time_step(const Scene& s) {
  ResolvedContact law = resolve_contact(s);
  TimeStepPlan plan = plan_time_step(s, law);
  if (plan.dt > law.dt_stable && !s.allow_unstable) {
    std::ostringstream m;
    m << "dt = " << plan.dt << " s exceeds the stable bound " << law.dt_stable << " s of the stiffest mode ("
      << law.stiffest_mode << "); allowed: dt <= " << law.dt_stable << " s; lower the time step or pass --allow-unstable";
    throw SpecError(s.time_step.dt ? "/time_step/dt" : "/time_step/fraction_of_contact_time", m.str());
  }
}

std::vector<std::string> native_ignored_fields(const Scene& scene) {
  // Box2D's own section, and the tangential spring of models that have none.
  const ContactModelDef& m = find_contact_model(scene.contact_model, "/contact_model");
  const bool spring = m.keeps_tangential_history();
  std::vector<std::string> out;
  for (const auto& leaf : scene.leaves) {
    bool box2d = leaf.rfind("/box2d", 0) == 0;
    bool k_t = leaf.size() > 4 && leaf.compare(leaf.size() - 4, 4, "/k_t") == 0 && leaf.rfind("/materials", 0) == 0;
    if (box2d || (k_t && !spring)) out.push_back(leaf);
  }
  return out;
}

std::vector<std::string> native_used_fields(const Scene& scene) {
  auto ignored = native_ignored_fields(scene);
  std::vector<std::string> out;
  for (const auto& leaf : scene.leaves)
    if (std::find(ignored.begin(), ignored.end(), leaf) == ignored.end()) out.push_back(leaf);
  return out;
}

}  // namespace shaker
