// The native soft-sphere DEM backend's adapter: the common scene into the hot arrays, the state
// out (in spawn order) and the record of what is active; the backend table's entry points. The
// step's stages are in step_stages.cpp, the threaded advance in threaded_advance.cpp.

#include "native_backend/native_backend.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "contact/contact_law.h"
#include "native_backend/native_backend_impl.h"
#include "native_backend/spatial_order.h"
#include "scene/packing.h"
#include "util/spec_error.h"

namespace shaker {
namespace native {

NativeBackend::NativeBackend(const Scene& s, int threads)
    : scene_(s),
      law_(resolve_contact(s)),
      plan_(plan_time_step(s, law_)),
      motion_(s.vibration),
      nl_(s.native.skin_over_d * s.particles.d_mean(), false),
      threads_(std::clamp(threads, 1, 64)) {
#ifndef SHAKER_HAVE_OPENMP
  threads_ = 1;  // built without OpenMP: recorded as 1 in active()
#endif
  touching_.resize(static_cast<std::size_t>(threads_));
  // Leave out what the scene does not need: no history without friction, no rotation without torque.
  kernels_ = law_.model;
  if (law_.pp.mu == 0 && (law_.pw.mu == 0 || !s.container.present))
    kernels_ = law_.model.with_tangential(TangentialModel::None);
  rotation_ = kernels_.applies_torque();
  const bool history = kernels_.keeps_history();
  if (kernels_.history_size > 1)  // the list and the wall contacts keep one double per contact
    throw std::logic_error("native backend: tangential history of more than one double is not stored");
  nl_ = NeighbourList(s.native.skin_over_d * s.particles.d_mean(), history);
  inner_ = InnerPairList(kInnerSkinFraction * s.native.skin_over_d * s.particles.d_mean());

  check_native_time_step(s, law_);  // the law resolved once (a Hertz calibration takes ~1 s)

  auto init = initial_particles(s);
  const std::size_t n = init.size();
  p_.resize(n);
  id_.resize(n);
  for (std::size_t i = 0; i < n; ++i) id_[i] = static_cast<std::int32_t>(i);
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
    r_max_ = std::max(r_max_, 0.5 * q.d);
  }
  if (history)
    for (auto& v : wc_.xi) v.assign(n, 0.0);
  wc_.touching.assign(n, 0);
  g_.floor = s.container.present && s.container.floor;
  g_.left = s.container.present && s.container.left;
  g_.right = s.container.present && s.container.right;
  g_.width = s.container.width;
  g_.cos_l = std::cos(s.container.tilt_left), g_.sin_l = std::sin(s.container.tilt_left);
  g_.cos_r = std::cos(s.container.tilt_right), g_.sin_r = std::sin(s.container.tilt_right);
  double aw = s.vibration.amplitude * 2 * M_PI * s.vibration.frequency;
  limits_.max_overlap_fraction = s.native.max_overlap_fraction;
  limits_.ke_factor = s.native.ke_blowup_factor;
  limits_.dt = plan_.dt;
  limits_.energy_scale = ke0 + 0.5 * mass * aw * aw + mass * s.gravity * std::max(top, s.particles.d_mean());
  if (threads_ > 1) sched_ = ThreadSchedule(threads_);
  if (!nl_.build(p_.x, p_.y, p_.r)) throw SpecError("/particles", "non-finite initial particle position");
  if (s.native.sort_interval > 0) {
    sort_spatially();
    nl_.build(p_.x, p_.y, p_.r);
  }
  limits_.energy_scale += initial_elastic_energy();
  for (std::size_t i = 0; i < n; ++i) p_.f[i] = {0, -s.gravity * p_.m[i], 0};  // see kick_drift
  compute_forces();  // forces at t = 0 for the first half kick
}

bool NativeBackend::report_wall_tangential(bool on) {
  // From the next force pass on; a restored state brings its own.
  for (auto& v : wc_.ft)
    if (!on) v.clear();
    else if (v.size() != p_.size()) v.assign(p_.size(), 0.0);
  return true;
}

double NativeBackend::initial_elastic_energy() const {
  // A scene may start with overlaps (an explicit list, a prestressed chain): their spring energy
  // is set free as kinetic energy, which the energy guard must not take for a blow-up. The normal
  // springs' energy, k delta^2 / 2 (linear) or 2/5 k delta^2.5 (Hertz); generated beds start apart.
  const bool hertz = law_.model.normal == NormalModel::Hertz;
  auto energy = [&](double k, double delta) {
    return delta <= 0 ? 0.0 : hertz ? 0.4 * k * std::pow(delta, 2.5) : 0.5 * k * delta * delta;
  };
  double e = 0;
  const auto& start = nl_.row_start();
  const auto& j = nl_.partner();
  for (std::size_t i = 0; i + 1 < start.size(); ++i)
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::size_t b = static_cast<std::size_t>(j[static_cast<std::size_t>(k)]);
      const double dx = p_.x[b] - p_.x[i], dy = p_.y[b] - p_.y[i];
      e += energy(law_.pp.k_n, p_.r[i] + p_.r[b] - std::sqrt(dx * dx + dy * dy));
    }
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (g_.floor) e += energy(law_.pw.k_n, p_.r[i] - (p_.y[i] - g_.y_floor));
    if (g_.left) e += energy(law_.pw.k_n, p_.r[i] - g_.left_distance(p_.x[i], p_.y[i]));
    if (g_.right) e += energy(law_.pw.k_n, p_.r[i] - g_.right_distance(p_.x[i], p_.y[i]));
  }
  return e;
}

void NativeBackend::read_state(ParticleState& out) const {
  if (ahead_) throw std::logic_error("native backend: read_state() called from advance()'s after_step (the particles are already in the next step)");
  // In spawn order, whatever the slots' order.
  const std::size_t n = p_.size();
  const double h = 0.5 * plan_.dt;
  for (auto* v : {&out.x, &out.y, &out.vx, &out.vy, &out.omega, &out.m, &out.d}) v->resize(n);
  out.wall_tangential.assign(wc_.ft[1].empty() ? 0 : n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(id_[k]);
    out.x[i] = p_.x[k], out.y[i] = p_.y[k], out.vx[i] = p_.vx[k], out.vy[i] = p_.vy[k];
    out.omega[i] = p_.w[k], out.m[i] = p_.m[k], out.d[i] = 2 * p_.r[k];
    if (!wc_.ft[1].empty()) {
      // Along each side wall's upward tangent: t = (-n_y, n_x) points up the left wall, down the right.
      const std::uint8_t w = wc_.touching[k];
      out.wall_tangential[i] = ((w & 2) ? wc_.ft[1][k] : 0.0) - ((w & 4) ? wc_.ft[2][k] : 0.0);
    }
    if (kick_pending_) {  // the deferred half kick, the same expression as kick()
      out.vx[i] += h * p_.f[k].x * p_.inv_m[k];
      out.vy[i] += h * p_.f[k].y * p_.inv_m[k];
      if (rotation_) out.omega[i] += h * p_.f[k].t * p_.inv_I[k];
    }
  }
}

nlohmann::json NativeBackend::active() const {
  const bool history = !nl_.history().empty() || !wc_.xi[0].empty();
  std::size_t bytes = nl_.bytes() + inner_.bytes() + wall_candidates_.bytes() + p_.size() * (9 * sizeof(double) + sizeof(ForceTorque) + 1 + sizeof(std::int32_t));
  for (const auto& v : wc_.xi) bytes += v.capacity() * sizeof(double);
  for (const auto& t : touching_) bytes += t.entry.capacity() * (3 * sizeof(std::int32_t) + 7 * sizeof(double));
  bytes += sched_.bytes();
  return {{"contact_model", law_.model.name},
          {"force_kernels", {{"normal", std::string(to_string(kernels_.normal))},
                             {"damping", std::string(to_string(kernels_.damping))},
                             {"tangential", std::string(to_string(kernels_.tangential))},
                             {"normal_force_clamped", law_.clamp}}},
          {"tangential_history", history},
          {"rotation", rotation_},
          {"wall_load_recording", record_},
          {"integrator", "velocity Verlet (kick-drift-kick), dashpot and slip at the half-step velocity"},
          {"spatial_sort", {{"every_rebuilds", scene_.native.sort_interval}, {"sorts", sorts_},
                            {"order", "grid cells column by column, bottom to top; observers see spawn order"}}},
          {"neighbour_search", {{"method", "cell grid + half Verlet list (CSR)"},
                                {"skin_m", nl_.skin()},
                                {"rebuild_rule", "max displacement > skin/2"},
                                {"rebuilds", nl_.rebuilds()},
                                {"listed_pairs_per_particle",
                                 p_.size() ? static_cast<double>(nl_.pair_count()) / static_cast<double>(p_.size()) : 0}}},
          {"dt_s", plan_.dt},
          {"steps_per_cycle", plan_.steps_per_cycle},
          {"threads", threads_},
          {"thread_split", {{"mode", to_string(scene_.native.thread_split)},
                            {"applies", threads_ > 1},
                            {"entry_shares", sched_.share},
                            {"resplits", sched_.resplits},
                            {"earlier_rows", [&] {  // per thread: rows of earlier blocks it computes again
                               std::vector<std::size_t> v;
                               for (std::size_t t = 0; t < sched_.earlier_from.size(); ++t) v.push_back(sched_.row_split[t] - sched_.earlier_from[t]);
                               return v;
                             }()},
                            {"sched_.boundaryparticles", [&] {
                               std::vector<std::size_t> v;
                               for (const auto& b : sched_.boundary) v.push_back(b.size());
                               return v;
                             }()}}},
          {"memory_bytes_per_particle", p_.size() ? static_cast<double>(bytes) / static_cast<double>(p_.size()) : 0},
          {"runtime_guard", {{"interval_steps", scene_.native.guard_interval},
                             {"max_overlap_fraction", limits_.max_overlap_fraction},
                             {"ke_blowup_factor", limits_.ke_factor},
                             {"energy_scale_J", limits_.energy_scale}}}};
}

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

void check_native_time_step(const Scene& s) { check_native_time_step(s, resolve_contact(s)); }

void check_native_time_step(const Scene& s, const ResolvedContact& law) {
  TimeStepPlan plan = plan_time_step(s, law);
  if (plan.dt > law.dt_stable && !s.allow_unstable) {
    std::ostringstream m;
    m << "dt = " << plan.dt << " s exceeds the stable bound " << law.dt_stable << " s of the stiffest mode ("
      << law.stiffest_mode << "); allowed: dt <= " << law.dt_stable << " s; lower the time step or pass --allow-unstable";
    throw SpecError(s.time_step.dt ? "/time_step/dt" : "/time_step/fraction_of_contact_time", m.str());
  }
}

std::vector<std::string> native_ignored_fields(const Scene& scene) {
  // Box2D's own section, and the material parameters no sub-model of the scene's model reads.
  const ContactModel m = find_contact_model(scene.contact_model, "/contact_model");
  std::vector<std::string> out;
  for (const auto& leaf : scene.leaves) {
    bool box2d = leaf.rfind("/box2d", 0) == 0;
    auto ends = [&](const char* suffix) {
      std::string sfx(suffix);
      return leaf.rfind("/materials", 0) == 0 && leaf.size() > sfx.size() &&
             leaf.compare(leaf.size() - sfx.size(), sfx.size(), sfx) == 0;
    };
    bool unused_spring = ends("/k_t") && !m.reads_param(kTangentialStiffness);
    bool unused_mu = ends("/mu") && !m.reads_param(kFriction);
    if (box2d || unused_spring || unused_mu) out.push_back(leaf);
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
