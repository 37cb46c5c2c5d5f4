// The native backend's restart: everything a step carries to the next, saved and restored exactly.
// A step leaves behind more than the particles: the deferred half kick and the forces it needs, the
// neighbour list with its reference positions (when the next rebuild comes), the tangential
// springs of every pair and wall contact, the wall candidates, the slot order of the spatial sort
// and the counters that time the next sort, and the container's clock. With all of them restored a
// continued run has the bits of the uninterrupted one (tests/native_backend/restart_test.cpp).

#include <string>

#include "native_backend/native_backend_impl.h"

namespace shaker::native {

namespace {

std::string hex(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

}  // namespace

nlohmann::json NativeBackend::dynamics_key(bool shaking) const {
  // Everything the saved members were made with. The vibration only once the container moves: a
  // settled bed can be shaken at any amplitude, a shaking one only at its own.
  const ContainerSpec& c = scene_.container;
  // The law's resolved constants and sub-models; not what it derives for people (contact times of
  // the smallest and largest pairs, the speed a calibration was made at): those follow the size
  // sample and the vibration, while the constants are what a step uses.
  const nlohmann::json full = law_.to_json();
  nlohmann::json law = nlohmann::json::object();
  for (const char* key : {"name", "roles", "particle_particle", "particle_wall", "normal_force_clamped", "coulomb_cap"})
    if (full.contains(key)) law[key] = full[key];
  nlohmann::json k = {{"particles", p_.size()},
                      {"dt", hex(plan_.dt)},
                      {"skin", hex(nl_.skin())},
                      {"sort_interval", scene_.native.sort_interval},
                      {"contact_law", law.dump()},
                      {"kernels", std::string(to_string(kernels_.normal)) + "/" + std::string(to_string(kernels_.damping)) + "/" +
                                      std::string(to_string(kernels_.tangential))},
                      {"gravity", hex(scene_.gravity)},
                      {"container", {{"present", c.present}, {"floor", c.floor}, {"left", c.left}, {"right", c.right},
                                     {"width", hex(c.width)}, {"wall_height", hex(c.wall_height)},
                                     {"tilt_left", hex(c.tilt_left)}, {"tilt_right", hex(c.tilt_right)}}}};
  if (shaking)
    k["vibration"] = {{"amplitude", hex(scene_.vibration.amplitude)}, {"frequency", hex(scene_.vibration.frequency)},
                      {"ramp_cycles", scene_.vibration.ramp_cycles}};
  return k;
}

void NativeBackend::persist(StateArchive& a) {
  a("t", t_), a("steps", steps_), a("contacts", contacts_), a("sorts", sorts_);
  a("kick_pending", kick_pending_);
  a("id", id_);
  a("x", p_.x), a("y", p_.y), a("vx", p_.vx), a("vy", p_.vy), a("w", p_.w);
  persist_forces(a);
  a("wall_xi_floor", wc_.xi[0]), a("wall_xi_left", wc_.xi[1]), a("wall_xi_right", wc_.xi[2]);
  a("wall_touching", wc_.touching);
  a("wall_ft_floor", wc_.ft[0]), a("wall_ft_left", wc_.ft[1]), a("wall_ft_right", wc_.ft[2]);
  a.nest("neighbour_list", [&](StateArchive& s) { nl_.persist(s); });
  a.nest("wall_candidates", [&](StateArchive& s) { wall_candidates_.persist(s); });
  a.nest("container_clock", [&](StateArchive& s) { motion_.persist(s); });
}

/// The force records as three arrays, fx, fy and tq (the saved state's layout). Restored records
/// of unequal arrays are left empty, which check_restored refuses.
void NativeBackend::persist_forces(StateArchive& a) {
  std::vector<double> fx, fy, tq;
  if (a.saving())
    for (const ForceTorque& q : p_.f) fx.push_back(q.x), fy.push_back(q.y), tq.push_back(q.t);
  a("fx", fx), a("fy", fy), a("tq", tq);
  if (a.saving()) return;
  p_.f.clear();
  if (fx.size() != fy.size() || fx.size() != tq.size()) return;
  for (std::size_t i = 0; i < fx.size(); ++i) p_.f.push_back({fx[i], fy[i], tq[i]});
}

void NativeBackend::check_restored(std::size_t n) const {
  // A damaged file whose key still matches must not index past an array: every size and index is
  // checked before a step reads them.
  const auto fail = [](const std::string& what) { throw StateError("native backend state: " + what); };
  for (const auto* v : {&p_.x, &p_.y, &p_.vx, &p_.vy, &p_.w})
    if (v->size() != n) fail("a particle array of " + std::to_string(v->size()) + " entries, the scene has " + std::to_string(n));
  if (p_.f.size() != n) fail("the force arrays have " + std::to_string(p_.f.size()) + " entries (or unequal lengths), the scene has " + std::to_string(n));
  if (id_.size() != n) fail("the slot order has the wrong length");
  std::vector<char> seen(n, 0);
  for (std::int32_t i : id_) {
    if (i < 0 || static_cast<std::size_t>(i) >= n || seen[static_cast<std::size_t>(i)]) fail("the slot order is not a permutation");
    seen[static_cast<std::size_t>(i)] = 1;
  }
  for (const auto& v : wc_.xi)
    if (v.size() != (kernels_.keeps_history() ? n : 0)) fail("a wall spring array has the wrong length");
  for (const auto& v : wc_.ft)
    if (!v.empty() && v.size() != n) fail("a wall force array has the wrong length");
  if (wc_.touching.size() != n) fail("the wall contact flags have the wrong length");
  if (!nl_.consistent(n)) fail("the neighbour list is inconsistent (sizes or partner indices)");
  if (!wall_candidates_.consistent(n)) fail("the wall candidates are out of range");
}

nlohmann::json NativeBackend::save_state() const {
  if (ahead_) throw std::logic_error("native backend: save_state() called from advance()'s after_step");
  StateArchive a;
  nlohmann::json key = dynamics_key(motion_.started());
  a("key", key);
  auto* self = const_cast<NativeBackend*>(this);
  self->inner_.sync_to(self->nl_);  // the springs in use, into the list that is saved
  self->persist(a);  // persist only reads when saving
  return a.take();
}

RestoreOutcome NativeBackend::restore_state(const nlohmann::json& saved) {
  if (!saved.is_object() || !saved.contains("key")) return {false, "the state holds no native backend section"};
  // The clock decides whether the vibration belongs to the key: compare with the saved one's.
  const bool saved_started = saved.contains("container_clock") && saved["container_clock"].value("started", false);
  const nlohmann::json key = dynamics_key(saved_started);
  const nlohmann::json& theirs = saved["key"];
  for (auto it = key.begin(); it != key.end(); ++it)
    if (!theirs.contains(it.key()) || theirs[it.key()] != it.value())
      return {false, "the state was saved with another " + it.key() + " (" +
                         (theirs.contains(it.key()) ? theirs[it.key()].dump() : std::string("none")) + ", this scene: " +
                         it.value().dump() + "): the springs and the list are made afresh from its particles"};
  // Radii, masses and inertia are the scene's, by spawn id: the slots' order is the saved one.
  const std::size_t n = p_.size();
  std::vector<double> r(n), m(n), inv_m(n), inv_I(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(id_[k]);
    r[i] = p_.r[k], m[i] = p_.m[k], inv_m[i] = p_.inv_m[k], inv_I[i] = p_.inv_I[k];
  }
  StateArchive a(saved, "native backend state");
  persist(a);
  inner_.forget();  // made again from the restored list
  check_restored(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(id_[k]);
    p_.r[k] = r[i], p_.m[k] = m[i], p_.inv_m[k] = inv_m[i], p_.inv_I[k] = inv_I[i];
  }
  g_.y_floor = motion_.y(t_), g_.v_wall = motion_.v(t_), g_.top = g_.y_floor + scene_.container.wall_height;  // as prepare_forces left them
  g_t_ = t_;
  sched_.split_build = -1;  // the threads' row split is made again for the restored list
  failure_.reset();
  return {true, ""};
}

}  // namespace shaker::native
