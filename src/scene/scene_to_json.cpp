#include "scene/scene_json.h"

namespace shaker {

nlohmann::json scene_to_json(const Scene& s) {
  using nlohmann::json;
  auto pair = [](const MaterialPair& m) {
    json j = {{"k_n", m.k_n}, {"nu_n", m.nu_n}, {"k_t", m.k_t}, {"mu", m.mu}};
    if (m.restitution) j["restitution"] = *m.restitution;
    return j;
  };
  json j;
  j["description"] = s.description;
  j["seed"] = s.seed;
  j["backend"] = s.backend;
  j["gravity"] = s.gravity;
  j["contact_model"] = s.contact_model;
  j["particles"] = {{"count", s.particles.count},
                    {"diameter", {{"min", s.particles.d_min}, {"max", s.particles.d_max}}},
                    {"d_mean", s.particles.d_mean()},
                    {"density", s.particles.density},
                    {"inertia", s.particles.inertia == Inertia::Disc ? "disc" : "solid_sphere"},
                    {"explicit_list", !s.particles.list.empty()}};
  if (s.particles.packing == ParticleSpec::Packing::Triangular) j["particles"]["packing"] = "triangular";
  if (s.container.present) {
    json walls = json::array();
    if (s.container.floor) walls.push_back("floor");
    if (s.container.left) walls.push_back("left");
    if (s.container.right) walls.push_back("right");
    j["container"] = {{"width", s.container.width},
                      {"width_over_d", s.container.width / s.particles.d_mean()},
                      {"wall_height", s.container.wall_height},
                      {"walls", walls}};
    if (s.container.tilted())
      j["container"]["wall_tilt_deg"] = {{"left", s.container.tilt_left * 180 / M_PI}, {"right", s.container.tilt_right * 180 / M_PI}};
  }
  if (!s.materials.side_friction_phase.empty()) {
    json w = json::array();
    for (const auto& pw : s.materials.side_friction_phase) w.push_back({pw.from_deg, pw.to_deg});
    j["side_friction_phase_deg"] = w;
  }
  if (s.vibration.active()) {
    double w = 2 * M_PI * s.vibration.frequency;
    j["vibration"] = {{"frequency", s.vibration.frequency},
                      {"amplitude", s.vibration.amplitude},
                      {"amplitude_over_d", s.vibration.amplitude / s.particles.d_mean()},
                      {"gamma", s.vibration.gamma(s.gravity)},
                      {"a_omega_m_s", s.vibration.amplitude * w},
                      {"ramp_cycles", s.vibration.ramp_cycles}};
  }
  j["materials"] = {{"particle_particle", pair(s.materials.pp)}, {"particle_wall", pair(s.materials.pw)}};
  if (s.time_step.dt) j["time_step"]["dt"] = *s.time_step.dt;
  if (s.time_step.fraction_of_contact) j["time_step"]["fraction_of_contact_time"] = *s.time_step.fraction_of_contact;
  j["run"] = {{"settle", s.run.settle_enabled ? json{{"min_time", s.run.settle.min_time},
                                                      {"max_time", s.run.settle.max_time},
                                                      {"ke_per_particle_over_mgd", s.run.settle.ke_per_particle_over_mgd},
                                                      {"check_interval", s.run.settle.check_interval}}
                                               : json(false)},
              {"warmup_cycles", s.run.warmup_cycles},
              {"measure_cycles", s.run.measure_cycles},
              {"duration", s.run.duration}};
  if (s.run.until.active()) {
    json u = {{"max_cycles", s.run.until.max_cycles}};
    if (s.run.until.growth != 2) u["growth"] = s.run.until.growth;
    for (const auto& c : s.run.until.criteria)
      u[c.path] = c.rel > 0 ? json{{"ci_half_width_rel", c.rel}} : json{{"ci_half_width_abs", c.abs}};
    j["run"]["until"] = u;
  }
  j["observables"] = s.observables;
  if (s.wants("frames")) {
    json formats = json::array();
    if (s.frames.vtp) formats.push_back("vtp");
    if (s.frames.lammps) formats.push_back("lammps");
    j["frames"] = {{"per_cycle", s.frames.per_cycle}, {"cycles", {s.frames.first_cycle, s.frames.last_cycle}}, {"formats", formats}};
  }
  j["native"] = {{"clamp_normal", s.native.clamp_normal},
                 {"coulomb_cap", s.native.coulomb_cap_abs_normal ? "abs_normal" : "positive_normal"},
                 {"skin_over_d", s.native.skin_over_d},
                 {"max_overlap_fraction", s.native.max_overlap_fraction},
                 {"ke_blowup_factor", s.native.ke_blowup_factor},
                 {"guard_interval", s.native.guard_interval},
                 {"sort_interval", s.native.sort_interval},
                 {"thread_split", to_string(s.native.thread_split)}};
  j["box2d"] = {{"steps_per_cycle", s.box2d.steps_per_cycle},
                {"velocity_iterations", s.box2d.velocity_iterations},
                {"position_iterations", s.box2d.position_iterations},
                {"length_unit", s.box2d.length_unit},
                {"static_dt", s.box2d.static_dt},
                {"wall_thickness_over_d", s.box2d.wall_thickness_over_d},
                {"max_overlap_fraction", s.box2d.max_overlap_fraction},
                {"overlap_check_interval", s.box2d.overlap_check_interval}};
  if (s.box2d.restitution_threshold) j["box2d"]["restitution_threshold"] = *s.box2d.restitution_threshold;
  return j;
}

}  // namespace shaker
