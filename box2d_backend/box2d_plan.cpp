#include "box2d_backend/box2d_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <box2d/b2_common.h>

#include "contact/contact_law.h"
#include "contact/linear_contact.h"
#include "scene/time_step_limits.h"
#include "util/spec_error.h"

namespace shaker::box2d {

namespace {

/// The paper's linear law resolved for this scene. Box2D ignores contact_model, so e derived from
/// (k_n, nu_n) must not depend on it: it is the paper law's mean-pair e, the reference to which every
/// native model is calibrated (and it avoids the Hertz calibration's cost).
ResolvedContact reference_law(const Scene& scene) {
  Scene linear = scene;
  linear.contact_model = "paper_linear";
  return resolve_contact(linear);
}

bool has_wall_fixtures(const ContainerSpec& c) { return c.present && (c.floor || c.left || c.right); }

}  // namespace

void check_box2d_time_step(const Scene& s, double dt) {
  // Every run: a step count beyond a long would wrap, whatever --allow-unstable says.
  check_step_counts(s, dt, s.vibration.active() ? "/box2d/steps_per_cycle" : "/box2d/static_dt");
  if (dt <= kMaxBox2DDt * (1 + 1e-9) || s.allow_unstable) return;
  std::ostringstream m;
  if (s.vibration.active()) {
    const long min_spc = static_cast<long>(std::ceil(1.0 / s.vibration.frequency / kMaxBox2DDt - 1e-9));
    m << "dt = " << dt << " s (" << s.box2d.steps_per_cycle << " steps per cycle at " << s.vibration.frequency
      << " Hz) exceeds " << kMaxBox2DDt << " s, beyond which the stability map found Box2D wrong "
      << "(docs/stability.md); allowed: steps_per_cycle >= " << min_spc << ", or pass --allow-unstable";
    throw SpecError("/box2d/steps_per_cycle", m.str());
  }
  m << "static_dt = " << dt << " s exceeds " << kMaxBox2DDt << " s, beyond which the stability map found Box2D "
    << "wrong (docs/stability.md); allowed: static_dt <= " << kMaxBox2DDt << ", or pass --allow-unstable";
  throw SpecError("/box2d/static_dt", m.str());
}

Box2DPlan plan_box2d(const Scene& s) {
  Box2DPlan p;
  // Box2D mixes one friction per fixture into each contact when the contact begins; a friction that
  // switches with the phase would need every wall contact re-mixed each step. Refused, not ignored:
  // a run without the gate would answer another question.
  if (!s.materials.side_friction_phase.empty())
    throw SpecError("/materials/particle_wall/side_friction_phase_deg",
                    "the side walls' phase-gated friction runs on the native backend only (Box2D keeps a fixture's "
                    "friction for the whole run); remove it or use --backend native");
  const double d = s.particles.d_mean();
  p.units.length_m = s.box2d.length_unit;
  p.units.mass_kg = sphere_mass(s.particles.density, d);

  if (s.vibration.active()) {
    p.steps_per_cycle = s.box2d.steps_per_cycle;
    p.dt = 1.0 / s.vibration.frequency / static_cast<double>(p.steps_per_cycle);
    p.dt_source = "vibration period / box2d.steps_per_cycle";
  } else {
    p.dt = s.box2d.static_dt;
    p.dt_source = "box2d.static_dt (the container does not vibrate)";
  }
  check_box2d_time_step(s, p.dt);
  p.h = static_cast<float>(p.units.time(p.dt));
  p.velocity_iterations = s.box2d.velocity_iterations;
  p.position_iterations = s.box2d.position_iterations;
  p.gravity = s.gravity;
  p.has_walls = has_wall_fixtures(s.container);

  // Restitution: the spec's value, else the mean pair's e of the paper law with the spec's k_n, nu_n.
  const bool derive_pp = !s.materials.pp.restitution;
  const bool derive_pw = p.has_walls && !s.materials.pw.restitution;
  if (derive_pp || derive_pw) {
    ResolvedContact law = reference_law(s);
    if (derive_pp)
      p.e_pp = {law.pp_mean.e, "e of the paper linear law for the mean-diameter pair (materials.particle_particle.k_n, nu_n)",
                law.pp_small.e, law.pp_large.e};
    if (derive_pw)
      p.e_pw = {law.pw_mean.e, "e of the paper linear law for a mean-diameter particle on a wall (materials.particle_wall.k_n, nu_n)"};
  }
  if (!derive_pp) p.e_pp = {*s.materials.pp.restitution, "materials.particle_particle.restitution"};
  if (p.has_walls && !derive_pw) p.e_pw = {*s.materials.pw.restitution, "materials.particle_wall.restitution"};
  p.mu_pp = s.materials.pp.mu;
  p.mu_pw = p.has_walls ? s.materials.pw.mu : 0;
  if (!p.has_walls) p.e_pw = {0, "no walls"};
  p.materials = map_materials(p.mu_pp, p.e_pp.e, p.mu_pw, p.e_pw.e, p.has_walls);

  // Restitution threshold (m/s), from the float values Box2D will use.
  p.e_max = p.materials.pp.e;
  if (p.has_walls) p.e_max = std::max(p.e_max, static_cast<double>(p.materials.pw.e));
  const double gh = s.gravity * static_cast<double>(p.h);
  if (gh <= 0) p.micro_bounce_bound = 0;
  else if (p.e_max < 1) p.micro_bounce_bound = gh / (1 - p.e_max);
  else p.micro_bounce_bound = std::numeric_limits<double>::infinity();

  if (s.box2d.restitution_threshold) {
    p.restitution_threshold = *s.box2d.restitution_threshold;
    p.threshold_source = "box2d.restitution_threshold";
  } else if (gh <= 0) {
    p.restitution_threshold = 0;
    p.threshold_source = "no gravity: no micro-bounce bound, every approaching contact uses e";
  } else if (p.e_max < 1) {
    p.restitution_threshold = kThresholdOverBound * p.micro_bounce_bound;
    p.threshold_source = "1.5 g dt / (1 - e_max)";
  } else {
    p.restitution_threshold = kThresholdOverGhForElastic * gh;
    p.threshold_source = "e_max = 1 fallback: 2 g dt (keeps resting contacts at rest; no finite bound exists)";
  }
  if (std::isfinite(p.micro_bounce_bound)) {
    p.threshold_below_bound = p.restitution_threshold < p.micro_bounce_bound;
    if (p.threshold_below_bound)
      p.threshold_warning = "threshold below the micro-bounce bound g dt / (1 - e_max): resting contacts bounce "
                            "forever at e g dt / (1 - e)";
  } else if (p.restitution_threshold <= gh) {
    // e_max = 1: a resting contact reaches the solver at g dt and rebounds elastically unless the
    // threshold is above that.
    p.threshold_warning = "e_max = 1 and threshold <= g dt: resting contacts bounce and gain g dt per bounce";
  }
  // A threshold the user set below the bound was found silently wrong by the stability map (e = 0.98,
  // threshold 0: the bed's kinetic energy moves 14 % at half the step, beyond the seed-to-seed
  // spread): refused unless the scene allows unstable settings.
  if (!p.threshold_warning.empty() && s.box2d.restitution_threshold && !s.allow_unstable) {
    std::ostringstream m;
    m << "restitution_threshold = " << p.restitution_threshold << " m/s: " << p.threshold_warning
      << ", and the bed's energy then depends on the step (docs/stability.md); allowed: restitution_threshold ";
    if (std::isfinite(p.micro_bounce_bound)) m << ">= " << p.micro_bounce_bound << " m/s (g dt / (1 - e_max))";
    else m << "> " << gh << " m/s (g dt, e_max = 1)";
    m << ", or leave it out (default 1.5 g dt / (1 - e_max)), or pass --allow-unstable";
    throw SpecError("/box2d/restitution_threshold", m.str());
  }

  p.wall_thickness = s.box2d.wall_thickness_over_d * d;
  p.wall_skin = p.units.length_si(b2_polygonRadius);
  return p;
}

nlohmann::json Box2DPlan::to_json() const {
  using nlohmann::json;
  const UnitScale& u = units;
  const double h_s = static_cast<double>(h);
  auto finite_or_null = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json threshold = {
      {"value_m_s", restitution_threshold},
      {"value_box2d_units", u.velocity(restitution_threshold)},
      {"source", threshold_source},
      {"e_max", e_max},
      {"micro_bounce_bound_m_s", finite_or_null(micro_bounce_bound)},
      {"micro_bounce_bound_formula", "g dt / (1 - e_max)"},
      {"below_bound", threshold_below_bound},
      {"set_on", "every fixture (Box2D mixes thresholds by min)"}};
  if (!threshold_warning.empty()) threshold["warning"] = threshold_warning;
  if (!std::isfinite(micro_bounce_bound))
    threshold["note"] = "e_max = 1: no finite bound; Box2D applies e after the step's gravity, so every bounce "
                        "faster than the threshold gains g dt";
  json restitution_behaviour = {
      {"rule", "e applies to the relative normal speed after the step's gravity; impacts slower than the threshold are inelastic"},
      {"e_eff_pre_step", "e (1 + g dt / v_in)"},
      {"g_dt_m_s", gravity * h_s}};
  json pp_json = {{"mu", mu_pp}, {"restitution", e_pp.e}, {"restitution_source", e_pp.source}};
  if (e_pp.e_d_max_pair > 0)
    pp_json["paper_law_e_range"] = {{"d_min_pair", e_pp.e_d_min_pair}, {"d_max_pair", e_pp.e_d_max_pair},
                                    {"note", "Box2D uses the mean pair's e for every pair"}};
  return {
      {"contact_model", kBox2DContactModel},
      {"contact_model_description", kBox2DContactModelDescription},
      // The installed package is libbox2d 2.4.1 (Debian 2.4.1-3); its b2_version reads 2.4.0. Both are reported.
      {"library", "Box2D 2.4.1 (system libbox2d)"},
      {"b2_version", std::to_string(b2_version.major) + "." + std::to_string(b2_version.minor) + "." +
                         std::to_string(b2_version.revision)},
      {"units",
       {{"length_unit_m", u.length_m},
        {"time_unit_s", UnitScale::time_s},
        {"mass_unit_kg", u.mass_kg},
        {"mass_unit_is", "solid-sphere mass of the mean diameter"},
        {"velocity_unit_m_s", u.velocity_si(1)},
        {"force_unit_N", u.force_si(1, 1)}}},
      {"time_step",
       {{"dt_s", dt},
        {"dt_float_s", h_s},
        {"steps_per_cycle", steps_per_cycle > 0 ? json(steps_per_cycle) : json(nullptr)},
        {"source", dt_source}}},
      {"iterations", {{"velocity", velocity_iterations}, {"position", position_iterations}}},
      {"gravity_m_s2", gravity},
      {"materials",
       {{"particle_particle", pp_json},
        {"particle_wall", has_walls ? json{{"mu", mu_pw}, {"restitution", e_pw.e}, {"restitution_source", e_pw.source}}
                                    : json("no walls")},
        {"box2d", materials.to_json()}}},
      {"restitution_threshold", threshold},
      {"restitution_behaviour", restitution_behaviour},
      {"mass_and_inertia",
       {{"mass", "solid sphere rho pi d^3 / 6 (SetMassData after CreateFixture; fixture density 0)"},
        {"inertia", "m d^2 / 10 (solid_sphere) or m d^2 / 8 (disc)"}}},
      {"solver",
       {{"continuous_physics", true},
        {"bullet_bodies", false},
        {"sub_stepping", false},
        {"warm_starting", true},
        {"sleeping", false},
        {"why", "CCD on: cheap, catches fast particle-wall impacts; sleeping off: sleep tolerances are "
                "velocity constants in Box2D units and kinematic contact wakes islands anyway"}}},
      {"container",
       {{"body", "one kinematic body, one box fixture per wall; velocity set each step to (y(t+dt) - y_body) / dt"},
        {"wall_thickness_m", has_walls ? json(wall_thickness) : json(nullptr)},
        {"polygon_skin_m", wall_skin},
        {"skin_compensated", "boxes shrunk by the skin so the contact surface is the nominal wall face"},
        {"floor_extends_under_walls", true}}},
      {"compile_time_constants_si",
       {{"linear_slop_m", u.length_si(b2_linearSlop)},
        {"resting_penetration_m", u.length_si(b2_linearSlop)},
        {"polygon_radius_m", u.length_si(b2_polygonRadius)},
        {"aabb_extension_m", u.length_si(b2_aabbExtension)},
        {"aabb_multiplier", b2_aabbMultiplier},
        {"max_linear_correction_m", u.length_si(b2_maxLinearCorrection)},
        {"max_speed_m_s", u.velocity_si(b2_maxTranslation / h_s)},
        {"max_angular_speed_rad_s", u.angular_velocity_si(b2_maxRotation / h_s)},
        {"baumgarte", b2_baumgarte},
        {"toi_baumgarte", b2_toiBaumgarte},
        {"max_sub_steps", b2_maxSubSteps},
        {"max_toi_contacts", b2_maxTOIContacts}}}};
}

}  // namespace shaker::box2d
