#include "contact/contact_law.h"

#include "contact/cluster_modes.h"
#include "contact/kernel_dispatch.h"
#include "util/number_format.h"
#include "util/spec_error.h"

#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <tuple>

namespace shaker {

double pair_effective_mass(const Scene& s, double d1, double d2) {
  double m1 = sphere_mass(s.particles.density, d1);
  if (d2 <= 0) return m1;
  double m2 = sphere_mass(s.particles.density, d2);
  return m1 * m2 / (m1 + m2);
}

double rotational_factor(Inertia inertia) { return inertia == Inertia::Disc ? 3.0 : 3.5; }

namespace {

std::atomic<long> g_integrations{0};

template <NormalModel N, DampingModel D>
ImpactFigures integrate_normal_impact(const PairLaw& law, double m_eff, double v0, bool clamp) {
  ++g_integrations;
  // RK4 on m delta'' = -F(delta, delta'), from delta = 0, delta' = v0 until delta < 0 (or F < 0 when
  // clamped); F is the force pass's own normal law (normal_force.h), unclamped: the clamped
  // contact's end is found from the sign of F.
  auto force = [&](double d, double dd) {
    return normal_force<N, D, false>(NormalKernel<N>::integration_overlap(d), dd, law);
  };
  // Time scale estimate for the step: the spring's undamped contact time.
  const double t_est = NormalKernel<N>::undamped_contact_time(m_eff, law.k_n, v0);
  const double h = t_est / 20000;
  double d = 0, v = v0, t = 0;
  for (long i = 0; i < 10000000; ++i) {
    auto acc = [&](double dd, double vv) { return -force(dd, vv) / m_eff; };
    double k1d = v, k1v = acc(d, v);
    double k2d = v + 0.5 * h * k1v, k2v = acc(d + 0.5 * h * k1d, v + 0.5 * h * k1v);
    double k3d = v + 0.5 * h * k2v, k3v = acc(d + 0.5 * h * k2d, v + 0.5 * h * k2v);
    double k4d = v + h * k3v, k4v = acc(d + h * k3d, v + h * k3v);
    double nd = d + h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
    double nv = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    bool end = nd < 0 || (clamp && t > 0 && force(nd, nv) < 0);
    if (end) {
      // Linear interpolation of the end inside the step.
      double f0 = clamp ? force(d, v) : d, f1 = clamp ? force(nd, nv) : nd;
      double s = f0 / (f0 - f1);
      return {m_eff, -(v + s * (nv - v)) / v0, t + s * h};
    }
    d = nd, v = nv, t += h;
  }
  return {m_eff, NAN, NAN};
}

ImpactFigures integrate_normal_impact(const ContactModel& model, const PairLaw& law, double m_eff, double v0,
                                      bool clamp) {
  return with_normal_kernels(model, [&]<NormalModel N, DampingModel D>() {
    return integrate_normal_impact<N, D>(law, m_eff, v0, clamp);
  });
}

}  // namespace

long normal_impact_integrations() { return g_integrations.load(); }

ImpactFigures simulate_normal_impact(const ContactModel& model, const PairLaw& law, double m_eff, double v0,
                                     bool clamp) {
  // A pure function of these inputs, and a Hertz calibration integrates ~10^2 impacts of ~10^4 RK4
  // steps (about a second): `shaker run` resolves the law in its spec check, in the backend and for
  // the observers, so the figures are remembered (bitwise the same: the same integration). The
  // force depends on the normal and damping sub-models, k_n and nu_n only.
  using Key = std::tuple<int, int, double, double, double, double, bool>;
  static std::mutex mutex;
  static std::map<Key, ImpactFigures> memo;
  const Key key{static_cast<int>(model.normal), static_cast<int>(model.damping), law.k_n, law.nu_n, m_eff, v0, clamp};
  const bool finite = std::isfinite(law.k_n) && std::isfinite(law.nu_n) && std::isfinite(m_eff) && std::isfinite(v0);
  if (finite) {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = memo.find(key); it != memo.end()) return it->second;
  }
  const ImpactFigures f = integrate_normal_impact(model, law, m_eff, v0, clamp);
  if (finite) {
    std::lock_guard<std::mutex> lock(mutex);
    if (memo.size() >= 4096) memo.clear();  // bounded: a sweep over many materials
    memo.emplace(key, f);
  }
  return f;
}

namespace {

PairLaw linear_law(const MaterialPair& m, double m_eff_mean, bool clamp) {
  PairLaw p;
  p.k_n = m.k_n;
  p.nu_n = m.restitution ? dashpot_for_restitution(*m.restitution, m.k_n, m_eff_mean, clamp) : m.nu_n;
  p.k_t = m.k_t;
  p.mu = m.mu;
  return p;
}

/// Hertz spring + Hertz dashpot matching (e, t_c) at v_ref for m_eff: bisection on the dashpot for e,
/// fixed-point on the stiffness for t_c (t_c scales as k^(-2/5)).
PairLaw calibrate_hertz(const ContactModel& model, const PairLaw& lin, double m_eff, double e, double t_c,
                        double v_ref, bool clamp) {
  PairLaw p = lin;
  p.k_n = m_eff * std::pow(3.2145 / t_c, 2.5) * std::pow(v_ref, -0.5);  // undamped Hertz t_c
  for (int outer = 0; outer < 30; ++outer) {
    double crit = std::sqrt(m_eff * p.k_n);
    double lo = 0, hi = 5 * crit;
    for (int i = 0; i < 50; ++i) {
      p.nu_n = 0.5 * (lo + hi);
      if (simulate_normal_impact(model, p, m_eff, v_ref, clamp).e > e) lo = p.nu_n; else hi = p.nu_n;
    }
    double tc = simulate_normal_impact(model, p, m_eff, v_ref, clamp).t_c;
    double ratio = tc / t_c;
    p.k_n *= std::pow(ratio, 2.5);
    if (std::abs(ratio - 1) < 1e-6) break;
  }
  // Mindlin: keep the paper's ratio of tangential to normal (tangent) stiffness, dF_n/d delta = 1.5 k sqrt(delta).
  p.k_t = lin.k_t / lin.k_n * 1.5 * p.k_n;
  return p;
}

}  // namespace

ResolvedContact resolve_contact(const Scene& s) {
  ResolvedContact r;
  r.model = find_contact_model(s.contact_model, "/contact_model");
  r.clamp = s.native.clamp_normal;
  const double d = s.particles.d_mean();
  const double m_pp = pair_effective_mass(s, d, d), m_pw = pair_effective_mass(s, d, 0);
  // The paper's linear law is the reference for every model's calibration.
  PairLaw lin_pp = linear_law(s.materials.pp, m_pp, r.clamp);
  PairLaw lin_pw = linear_law(s.materials.pw, m_pw, r.clamp);
  LinearImpact ref_pp = linear_impact(lin_pp.k_n, lin_pp.nu_n, m_pp, r.clamp);
  LinearImpact ref_pw = linear_impact(lin_pw.k_n, lin_pw.nu_n, m_pw, r.clamp);
  r.e_compressive_pw = ref_pw.e_compressive;
  // Reference impact speed: the container's peak speed a*omega; 0.1 m/s for a static scene.
  r.v_ref = s.vibration.active() ? s.vibration.amplitude * 2 * std::numbers::pi * s.vibration.frequency : 0.1;

  r.pp = lin_pp, r.pw = lin_pw;
  if (r.model.normal == NormalModel::Hertz) {
    // The calibration matches the linear law's restitution and contact time; an overdamped linear
    // pair (zeta >= 1) has neither (the overlap never returns to zero), so there is nothing to match.
    for (const auto& [ref, field, m] : {std::tuple{&ref_pp, "/materials/particle_particle/nu_n", m_pp},
                                        std::tuple{&ref_pw, "/materials/particle_wall/nu_n", m_pw}})
      if (!(ref->zeta < 1))
        throw SpecError(field, "gives an overdamped contact (damping ratio " + format_number(ref->zeta, "%.3g") +
                                   "), which has no restitution or contact time for " + s.contact_model +
                                   " to be calibrated to: nu_n must be < " +
                                   format_number(2 * std::sqrt(ref == &ref_pp ? lin_pp.k_n * m : lin_pw.k_n * m), "%.4g") +
                                   " N s/m, the critical damping 2 sqrt(k_n m_eff) of the mean pair");
    r.pp = calibrate_hertz(r.model, lin_pp, m_pp, ref_pp.e, ref_pp.t_c, r.v_ref, r.clamp);
    r.pw = calibrate_hertz(r.model, lin_pw, m_pw, ref_pw.e, ref_pw.t_c, r.v_ref, r.clamp);
  }
  if (r.model.reads_param(kTangentialViscosity)) {
    // Slip of a sticking contact relaxes at rate 3.5 gamma_t / m_eff; match it to the normal omega_0.
    double f = rotational_factor(s.particles.inertia);
    r.pp.gamma_t = m_pp * ref_pp.omega0 / f;
    r.pw.gamma_t = m_pw * ref_pw.omega0 / f;
  }
  if (!r.model.reads_param(kFriction)) r.pp.mu = r.pw.mu = 0, r.pp.k_t = r.pw.k_t = 0;  // frictionless
  r.pp.tensile_cap = r.pw.tensile_cap = s.native.coulomb_cap_abs_normal ? 1.0 : 0.0;

  auto figures = [&](const PairLaw& law, double m_eff) {
    return simulate_normal_impact(r.model, law, m_eff, r.v_ref, r.clamp);
  };
  if (r.model.normal == NormalModel::Linear && r.model.damping == DampingModel::ConstantDashpot) {  // closed form
    auto lf = [&](const PairLaw& law, double m_eff) {
      LinearImpact li = linear_impact(law.k_n, law.nu_n, m_eff, r.clamp);
      return ImpactFigures{m_eff, li.e, li.t_c};
    };
    r.pp_mean = lf(r.pp, m_pp);
    r.pw_mean = lf(r.pw, m_pw);
    r.pp_small = lf(r.pp, pair_effective_mass(s, s.particles.d_min, s.particles.d_min));
    r.pp_large = lf(r.pp, pair_effective_mass(s, s.particles.d_max, s.particles.d_max));
  } else {
    r.pp_mean = figures(r.pp, m_pp);
    r.pw_mean = figures(r.pw, m_pw);
    r.pp_small = figures(r.pp, pair_effective_mass(s, s.particles.d_min, s.particles.d_min));
    r.pp_large = figures(r.pp, pair_effective_mass(s, s.particles.d_max, s.particles.d_max));
  }

  // Stable dt: the fastest of the normal and tangential-rotational modes of the lightest contact.
  // Velocity Verlet with a dashpot is stable for omega dt < 2 (sqrt(1+zeta^2) - zeta).
  const double f_rot = rotational_factor(s.particles.inertia);
  r.dt_stable = INFINITY;
  auto consider = [&](const char* name, double omega, double zeta) {
    double bound = 2.0 * (std::sqrt(1 + zeta * zeta) - zeta) / omega;
    if (bound < r.dt_stable) r.dt_stable = bound, r.stiffest_mode = name;
  };
  const bool walls = s.container.present;
  ClusterSprings cluster_pp, cluster_pw;
  double zeta_max = 0;
  for (int pass = 0; pass < (walls ? 2 : 1); ++pass) {
    const PairLaw& law = pass == 0 ? r.pp : r.pw;
    double m_eff = pass == 0 ? pair_effective_mass(s, s.particles.d_min, s.particles.d_min)
                             : pair_effective_mass(s, s.particles.d_min, 0);
    // Hertz: use the stiffness at the peak overlap of an impact at 4 v_ref (conservative).
    double k_eff = law.k_n, kt_eff = law.k_t, nu_eff = law.nu_n;
    if (r.model.normal == NormalModel::Hertz) {
      double v = 4 * r.v_ref;
      double dmax = std::pow(1.25 * m_eff * v * v / law.k_n, 0.4);
      k_eff = 1.5 * law.k_n * std::sqrt(dmax);
      kt_eff = law.k_t * std::sqrt(dmax);
      nu_eff = law.nu_n * std::pow(dmax, 0.25);
    }
    double zeta = nu_eff / (2 * std::sqrt(k_eff * m_eff));
    zeta_max = std::max(zeta_max, zeta);
    consider(pass == 0 ? "particle-particle normal (d_min pair)" : "particle-wall normal (d_min)",
             std::sqrt(k_eff / m_eff), zeta);
    // A tangential law acts only through its Coulomb cap mu F_n: with mu = 0 it exerts no force,
    // the contact has no tangential-rotational mode, and the bound is the normal one alone.
    const bool tangential_force = law.mu > 0;
    if (r.model.reads_param(kTangentialStiffness) && kt_eff > 0 && tangential_force)  // a tangential spring
      consider(pass == 0 ? "particle-particle tangential-rotational (d_min pair)"
                         : "particle-wall tangential-rotational (d_min)",
               std::sqrt(f_rot * kt_eff / m_eff), 0);
    if (r.model.reads_param(kTangentialViscosity) && law.gamma_t > 0 && tangential_force)
      // Explicit viscous slip relaxation: stable for rate * dt < 2.
      r.dt_stable = std::min(r.dt_stable, 2.0 * m_eff / (f_rot * law.gamma_t));
    // Several contacts at their peak at once: a Hertz contact's stiffness at the peak overlap of an
    // impact at v_ref (the bed landing on the floor), not of the rare single impact at 4 v_ref.
    double kc = k_eff, ktc = kt_eff;
    if (r.model.normal == NormalModel::Hertz) {
      const double dc = std::pow(1.25 * m_eff * r.v_ref * r.v_ref / law.k_n, 0.4);
      kc = 1.5 * law.k_n * std::sqrt(dc), ktc = law.k_t * std::sqrt(dc);
    }
    const bool spring = r.model.reads_param(kTangentialStiffness) && tangential_force;
    (pass == 0 ? cluster_pp : cluster_pw) = {kc, spring ? ktc : 0.0};
  }
  // Several contacts at once are faster than one (cluster_modes.h): the wall-disc-disc-wall chain,
  // the hexagonal packing and the packing on a floor, of the lightest discs, with the largest
  // damping ratio of the contacts (the bound falls as the damping grows: the safe side).
  const double d_min = s.particles.d_min, m_min = pair_effective_mass(s, d_min, 0);
  const double I_min = m_min * d_min * d_min * (s.particles.inertia == Inertia::Disc ? 1.0 / 8 : 1.0 / 10);
  if (!walls) cluster_pw = cluster_pp;
  const ClusterModes cm = cluster_modes(cluster_pp, cluster_pw, d_min, m_min, I_min);
  // Only the configurations the scene's discs can form: a chain needs two discs and both side
  // walls, a packing a disc with its six neighbours.
  const long n = s.particles.list.empty() ? s.particles.count : static_cast<long>(s.particles.list.size());
  const bool both_walls = walls && s.container.left && s.container.right;
  if (both_walls && n >= 2) consider("wall-disc-disc-wall chain (d_min)", cm.chain, zeta_max);
  if (n >= 7) consider("hexagonal packing (d_min)", cm.packing, zeta_max);
  if (n >= 7 && walls && s.container.floor) consider("hexagonal packing on the floor (d_min)", cm.floor_slab, zeta_max);
  return r;
}

TimeStepPlan plan_time_step(const Scene& s, const ResolvedContact& r) {
  TimeStepPlan p;
  const double tc = r.pp_mean.t_c;
  p.dt_requested = s.time_step.dt ? *s.time_step.dt : s.time_step.fraction_of_contact.value_or(0.1) * tc;
  p.dt = p.dt_requested;
  if (s.vibration.active()) {
    // Snap down to a whole number of steps per cycle (never a larger dt than asked for).
    double period = 1.0 / s.vibration.frequency;
    p.steps_per_cycle = static_cast<long>(std::ceil(period / p.dt_requested - 1e-9));
    p.dt = period / static_cast<double>(p.steps_per_cycle);
  }
  p.dt_over_tc = p.dt / tc;
  return p;
}

nlohmann::json ResolvedContact::to_json() const {
  auto pair = [](const PairLaw& p) {
    return nlohmann::json{{"k_n", p.k_n}, {"nu_n", p.nu_n}, {"k_t", p.k_t}, {"mu", p.mu}, {"gamma_t", p.gamma_t}};
  };
  auto fig = [](const ImpactFigures& f) {
    return nlohmann::json{{"m_eff_kg", f.m_eff}, {"restitution", f.e}, {"contact_time_s", f.t_c}};
  };
  return {{"name", model.name},
          {"description", model.description},
          {"roles", {{"normal", std::string(to_string(model.normal))},
                     {"damping", std::string(to_string(model.damping))},
                     {"tangential", std::string(to_string(model.tangential))}}},
          {"normal_force_clamped", clamp},
          {"coulomb_cap", "|F_t| <= mu * max(F_n, 0)"},
          {"particle_particle", pair(pp)},
          {"particle_wall", pair(pw)},
          {"calibration_speed_m_s", v_ref},
          {"mean_pair", fig(pp_mean)},
          {"mean_wall", fig(pw_mean)},
          {"d_min_pair", fig(pp_small)},
          {"d_max_pair", fig(pp_large)},
          {"wall_compressive_rebound_ratio", e_compressive_pw},
          {"dt_stable_s", dt_stable},
          {"stiffest_mode", stiffest_mode}};
}

}  // namespace shaker
