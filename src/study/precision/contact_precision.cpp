#include "study/precision/contact_precision.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "contact/contact_law.h"
#include "contact/linear_contact.h"
#include "scene/scene_json.h"

namespace shaker {

namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Table 1 (SI): d = 1 mm, solid spheres of density 2500 kg/m^3.
constexpr double kD = 1e-3, kRho = 2500;
constexpr double kKpp = 5289, kNupp = 8.337e-3, kKtpp = 5289, kMupp = 1.0;
constexpr double kKpw = 10580, kNupw = 1.667e-2, kKtpw = 10580, kMupw = 1.0;
/// Impact speed: a omega of the baseline (a/d = 1, 20 Hz).
constexpr double kSpeed = 0.1257;
/// Wall friction of the oblique case. At 45 degrees u_t0 / v_n = 1, and gross sliding throughout
/// the contact needs u_t0 > 3.5 mu (1 + e_c) v_n (notes, tangential contact), i.e. mu < 0.158 with
/// e_c = 0.808: Table 1's mu = 1 would stick (a k_t-dependent regime without a closed form).
constexpr double kMuOblique = 0.1;

enum class Geometry { Pair, Wall };

struct CaseDef {
  Geometry geo;
  double vn;  ///< approach speed along the normal (m/s)
  double vt;  ///< tangential speed of the centre (m/s), wall cases
  double mu_pw;
};

CaseDef case_def(const std::string& name) {
  const double c45 = std::cos(std::numbers::pi / 4);
  if (name == "normal_pair") return {Geometry::Pair, kSpeed, 0, kMupw};
  if (name == "normal_wall") return {Geometry::Wall, kSpeed, 0, kMupw};
  if (name == "oblique_sliding") return {Geometry::Wall, kSpeed * c45, kSpeed * c45, kMuOblique};
  throw std::invalid_argument("unknown precision case '" + name + "'");
}

double particle_mass() { return sphere_mass(kRho, kD); }
LinearImpact pair_impact() { return linear_impact(kKpp, kNupp, 0.5 * particle_mass(), false); }
LinearImpact wall_impact() { return linear_impact(kKpw, kNupw, particle_mass(), false); }

/// The compressive normal impulse ratio J_n / (m v_n) that friction acts with: (1 + e_c) for the
/// unclamped spring-dashpot (no friction in the tensile tail, Coulomb cap mu max(F_n, 0)), and
/// (1 + e) for Box2D's rigid impulse (the whole normal impulse is compressive).
double friction_impulse_ratio(const BackendEntry& b) {
  return b.rigid ? 1.0 + wall_impact().e : 1.0 + wall_impact().e_compressive;
}

json case_spec(const CaseDef& c, const BackendEntry& b, double fraction, double gap) {
  json spec;
  if (c.geo == Geometry::Pair) {
    spec["particles"] = {{"list", {{{"x", 0.0}, {"y", 0.0}, {"d", kD}, {"vx", 0.5 * c.vn}},
                                   {{"x", kD + gap}, {"y", 0.0}, {"d", kD}, {"vx", -0.5 * c.vn}}}},
                         {"density", kRho},
                         {"inertia", "solid_sphere"}};
  } else {
    spec["particles"] = {{"list", {{{"x", 0.005}, {"y", 0.5 * kD + gap}, {"d", kD}, {"vx", c.vt}, {"vy", -c.vn},
                                    {"omega", 0.0}}}},
                         {"density", kRho},
                         {"inertia", "solid_sphere"}};
    spec["container"] = {{"width", 0.01}, {"walls", {"floor"}}};
  }
  spec["materials"] = {{"particle_particle", {{"k_n", kKpp}, {"nu_n", kNupp}, {"k_t", kKtpp}, {"mu", kMupp}}},
                       {"particle_wall", {{"k_n", kKpw}, {"nu_n", kNupw}, {"k_t", kKtpw}, {"mu", c.mu_pw}}}};
  spec["gravity"] = 0.0;
  spec["run"] = {{"settle", false}, {"duration", 1e-3}};
  // The same dt on both backends: fraction x the mean-pair contact time of the closed form.
  b.set_time_step_fraction(spec, fraction, pair_impact().t_c);
  return spec;
}

/// What one reading of the state gives for a case.
struct Reading {
  double overlap = 0;  ///< m
  double vn = 0;       ///< relative normal velocity, approach positive (m/s)
  double vt = 0;       ///< tangential velocity of the centre (wall cases)
  double omega = 0;
};

Reading observe(Geometry g, const ParticleState& s) {
  Reading r;
  if (g == Geometry::Pair) {
    double dx = s.x[1] - s.x[0], dy = s.y[1] - s.y[0], dist = std::hypot(dx, dy);
    r.overlap = 0.5 * (s.d[0] + s.d[1]) - dist;
    r.vn = ((s.vx[0] - s.vx[1]) * dx + (s.vy[0] - s.vy[1]) * dy) / dist;
  } else {  // the floor is at y = 0 (static container)
    r.overlap = 0.5 * s.d[0] - s.y[0];
    r.vn = -s.vy[0];
    r.vt = s.vx[0];
    r.omega = s.omega[0];
  }
  return r;
}

struct Impact {
  double e = 0, t_c = 0, contact_steps = 0, dvt = 0, omega = 0, beta = 0;
  long steps = 0;
};

/// Each impact is simulated over the same window (approach, contact, free flight), so that the wall
/// time of a setting is what simulating that much time at its dt costs, on either backend.
double impact_window_s() { return 3.0 * pair_impact().t_c; }

Impact measure_impact(Backend& be, const CaseDef& c, double dt, double fraction) {
  ParticleState st;
  be.read_state(st);
  const Reading in = observe(c.geo, st);
  double prev = in.overlap, t_on = -1, t_off = -1;
  long contact_steps = 0, steps = 0;
  const long max_steps = 1000 + std::lround(50.0 / fraction);
  auto step = [&]() {
    be.step();
    ++steps;
    if (const NumericalFailure* f = be.failure())
      throw std::runtime_error("precision case: numerical failure (" + f->kind + ") at step " +
                               std::to_string(f->step) + ": " + f->message);
  };
  for (bool separated = false; !separated;) {
    if (steps >= max_steps) throw std::runtime_error("precision case: no separation within " + std::to_string(max_steps) + " steps");
    step();
    be.read_state(st);
    const Reading r = observe(c.geo, st);
    const bool touching = be.contact_count() > 0;
    if (touching) ++contact_steps;
    // Overlap crossings, interpolated linearly inside the step.
    if (t_on < 0 && r.overlap > 0) t_on = be.time() - dt * r.overlap / (r.overlap - prev);
    if (t_on >= 0 && t_off < 0 && r.overlap <= 0) t_off = be.time() - dt * r.overlap / (r.overlap - prev);
    prev = r.overlap;
    separated = t_off >= 0 && contact_steps > 0 && !touching;
  }
  // No force after separation (no gravity, nothing else to touch): at least two more steps, and on
  // to the end of the window, then read.
  step();
  do step();
  while (be.time() < impact_window_s() - 0.5 * dt);
  be.read_state(st);
  const Reading out = observe(c.geo, st);
  const double R = 0.5 * kD;
  Impact im;
  im.e = -out.vn / in.vn;
  im.t_c = t_off - t_on;
  im.contact_steps = static_cast<double>(contact_steps);
  im.dvt = in.vt - out.vt;
  im.omega = out.omega;
  // Contact-point slip of the bottom point: u_t = v_x + omega R.
  const double ut_in = in.vt + in.omega * R, ut_out = out.vt + out.omega * R;
  im.beta = ut_in != 0 ? -ut_out / ut_in : kNaN;
  im.steps = steps;
  return im;
}

struct MeanSd {
  double mean = 0, sd = 0;
};

MeanSd mean_sd(const std::vector<double>& v) {
  MeanSd m;
  for (double x : v) m.mean += x / static_cast<double>(v.size());
  if (v.size() > 1) {
    for (double x : v) m.sd += (x - m.mean) * (x - m.mean);
    m.sd = std::sqrt(m.sd / static_cast<double>(v.size() - 1));
  }
  return m;
}

PrecisionQuantity quantity(const std::string& name, const std::string& unit, const std::vector<double>& values,
                           double closed_form, const std::string& note = "") {
  MeanSd m = mean_sd(values);
  PrecisionQuantity q;
  q.name = name;
  q.unit = unit;
  q.measured = m.mean;
  q.sd = m.sd;
  q.closed_form = closed_form;
  q.rel_error = std::isfinite(closed_form) ? m.mean / closed_form - 1.0 : kNaN;
  q.note = note;
  return q;
}

}  // namespace

const PrecisionQuantity* PrecisionRow::find(const std::string& name) const {
  for (const auto& q : quantities)
    if (q.name == name) return &q;
  return nullptr;
}

const std::vector<std::string>& precision_cases() {
  static const std::vector<std::string> cases{"normal_pair", "normal_wall", "oblique_sliding"};
  return cases;
}

std::string precision_setting_label(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "t_c/%.4g", 1.0 / fraction);
  return buf;
}

PrecisionRow run_precision_case(const BackendEntry& backend, const std::string& case_name, double fraction,
                                const PrecisionOptions& opt) {
  const CaseDef c = case_def(case_name);
  // The backend's own dt, to place the onset at a chosen phase of a step.
  const double dt = backend.create(parse_scene(case_spec(c, backend, fraction, 0.0)), 1)->dt();

  PrecisionRow row;
  row.backend = backend.name;
  row.case_name = case_name;
  row.fraction = fraction;
  row.setting = precision_setting_label(fraction);
  row.dt_s = dt;
  row.phases = opt.phases;

  std::vector<Scene> scenes;
  std::vector<long> steps;
  std::vector<double> e, tc, tc_steps, dvt, omega, beta, csteps;
  for (int i = 0; i < opt.phases; ++i) {
    // Start one step plus a fraction of a step of travel away: the surfaces meet at (1 + phase) dt.
    const double phase = (i + 0.5) / opt.phases;
    scenes.push_back(parse_scene(case_spec(c, backend, fraction, (1.0 + phase) * c.vn * dt)));
    auto be = backend.create(scenes.back(), 1);
    Impact im = measure_impact(*be, c, dt, fraction);
    steps.push_back(im.steps);
    row.steps += im.steps;
    e.push_back(im.e);
    tc.push_back(im.t_c);
    tc_steps.push_back(im.contact_steps * dt);
    csteps.push_back(im.contact_steps);
    dvt.push_back(im.dvt);
    omega.push_back(im.omega);
    beta.push_back(im.beta);
  }
  row.contact_steps = mean_sd(csteps).mean;

  // Wall time: the same runs again, step() only (no reads), min over the repeats.
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < opt.repeat; ++r) {
    double total = 0;
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      auto be = backend.create(scenes[i], 1);
      auto t0 = std::chrono::steady_clock::now();
      for (long k = 0; k < steps[i]; ++k) be->step();
      total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    best = std::min(best, total);
  }
  row.wall_time_s = best;

  const bool rigid = backend.rigid;
  const LinearImpact li = c.geo == Geometry::Pair ? pair_impact() : wall_impact();
  row.quantities.push_back(quantity("e", "", e, li.e));
  if (case_name == "oblique_sliding") {
    const double J = friction_impulse_ratio(backend) * c.vn;  // J_n / m
    const double R = 0.5 * kD;
    row.quantities.push_back(quantity("dvt", "m/s", dvt, c.mu_pw * J));
    row.quantities.push_back(quantity("omega", "rad/s", omega, -2.5 * c.mu_pw * J / R));
    row.quantities.push_back(quantity("beta", "", beta, -1.0 + 3.5 * c.mu_pw * J / c.vt));
  } else if (rigid) {
    row.quantities.push_back(quantity("t_c_steps", "s", tc_steps, kNaN,
                                      "rigid impulse contact: no contact duration defined; measured contact steps x dt"));
  } else {
    row.quantities.push_back(quantity("t_c", "s", tc, li.t_c, "overlap crossings interpolated inside the step"));
    row.quantities.push_back(quantity("t_c_steps", "s", tc_steps, li.t_c, "steps with contact_count() > 0, x dt"));
  }
  return row;
}

json precision_closed_forms() {
  auto fig = [](const LinearImpact& li) {
    return json{{"m_eff_kg", li.m_eff}, {"omega0_rad_s", li.omega0}, {"zeta", li.zeta},
                {"t_c_s", li.t_c}, {"e", li.e}, {"e_compressive", li.e_compressive}};
  };
  const double c45 = std::cos(std::numbers::pi / 4);
  const double vn = kSpeed * c45, ut0 = kSpeed * c45;
  const LinearImpact w = wall_impact();
  json oblique = {{"incidence_deg", 45},
                  {"v_n_m_s", vn},
                  {"u_t0_m_s", ut0},
                  {"mu_pw", kMuOblique},
                  {"why_mu", "gross sliding throughout needs u_t0 > 3.5 mu (1 + e_c) v_n; at 45 deg, mu < 0.158 "
                             "(Table 1's mu = 1 sticks)"},
                  {"sliding_ratio_native", 3.5 * kMuOblique * (1 + w.e_compressive) * vn / ut0},
                  {"sliding_ratio_box2d", 3.5 * kMuOblique * (1 + w.e) * vn / ut0},
                  {"dvt", "mu (1 + e*) v_n; e* = e_c (native, compressive impulse only) or e (Box2D)"},
                  {"omega", "-2.5 mu (1 + e*) v_n / R (clockwise for +x motion)"},
                  {"beta", "-1 + 3.5 mu (1 + e*) v_n / u_t0"}};
  return {{"impact_speed_m_s", kSpeed},
          {"impact_window_s", impact_window_s()},
          {"d_m", kD},
          {"density_kg_m3", kRho},
          {"normal_force_clamped", false},
          {"pair", fig(pair_impact())},
          {"wall", fig(w)},
          {"oblique_sliding", oblique},
          {"dt", "fraction x t_c of the mean pair (native: time_step.fraction_of_contact_time; "
                 "Box2D: box2d.static_dt)"}};
}

json precision_backend_settings(const BackendEntry& backend) {
  Scene scene = parse_scene(case_spec(case_def("normal_wall"), backend, 0.1, 1e-6));
  if (backend.rigid) {
    json d = backend.describe(scene);
    const json& th = d["restitution_threshold"];
    return {{"restitution_pp", d["materials"]["particle_particle"]["restitution"]},
            {"restitution_pw", d["materials"]["particle_wall"]["restitution"]},
            {"restitution_source", d["materials"]["particle_wall"]["restitution_source"]},
            {"restitution_threshold_m_s", th["value_m_s"]},
            {"restitution_threshold_source", th["source"]},
            {"restitution_threshold_set_explicitly", false},
            {"threshold_note", "gravity 0: the threshold is 0 and every approaching contact uses e; the slowest "
                               "normal impact here (0.0889 m/s, oblique case) is far above it"},
            {"contact_model", "rigid impulse (no contact duration: t_c reported as contact steps x dt, error n/a)"},
            {"friction", "Coulomb, friction impulse capped at mu x normal impulse (sequential impulses)"},
            {"velocity_iterations", d["iterations"]["velocity"]},
            {"position_iterations", d["iterations"]["position"]}};
  }
  ResolvedContact law = resolve_contact(scene);
  return {{"contact_model", law.model.name},
          {"normal_force_clamped", law.clamp},
          {"dt_stable_s", law.dt_stable},
          {"stiffest_mode", law.stiffest_mode}};
}

}  // namespace shaker
