#include "results/scene_facts.h"

#include <cmath>
#include <numbers>

#include "scene/scene_json.h"

namespace shaker::report {

SceneFacts scene_facts(const nlohmann::json& spec, const nlohmann::json& result) {
  SceneFacts f;
  try {
    Scene s = parse_scene(spec);
    f.parsed = true;
    f.d_m = s.particles.d_mean();
    if (s.container.present && f.d_m > 0) f.W_over_d = s.container.width / f.d_m;
    if (s.particles.bed_depth_over_d > 0) f.H_nominal_over_d = s.particles.bed_depth_over_d;
    else if (s.particles.count > 0 && f.W_over_d > 0) f.H_nominal_over_d = s.particles.count / f.W_over_d;
    if (s.vibration.active()) {
      f.a_over_d = s.vibration.amplitude / f.d_m;
      f.frequency_hz = s.vibration.frequency;
      f.a_omega_m_s = s.vibration.amplitude * 2 * std::numbers::pi * s.vibration.frequency;
      if (s.gravity > 0) f.gamma = s.vibration.gamma(s.gravity);
    } else {
      f.a_over_d = 0;
      f.a_omega_m_s = 0;
      f.gamma = 0;
    }
    f.mu_pw = s.materials.pw.mu;
    f.default_contact_choices = s.materials.pp.k_t == s.materials.pp.k_n && s.materials.pw.k_t == s.materials.pw.k_n &&
                                !s.native.clamp_normal && !s.native.coulomb_cap_abs_normal &&
                                s.particles.inertia == Inertia::SolidSphere && s.materials.side_friction_phase.empty();
    f.tilt_left_deg = s.container.tilt_left * 180 / std::numbers::pi;
    f.tilt_right_deg = s.container.tilt_right * 180 / std::numbers::pi;
    f.mu_pp = s.materials.pp.mu;
    if (s.materials.pp.restitution) f.restitution = *s.materials.pp.restitution;
  } catch (const std::exception& e) {
    f.parse_error = e.what();
  }
  if (!(f.restitution == f.restitution)) {
    const nlohmann::json::json_pointer p("/spec/resolved/contact_law/mean_pair/restitution");
    if (result.contains(p) && result[p].is_number()) f.restitution = result[p].get<double>();
  }
  return f;
}

}  // namespace shaker::report
