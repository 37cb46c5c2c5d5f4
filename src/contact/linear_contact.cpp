#include "contact/linear_contact.h"

#include <cmath>
#include <numbers>

namespace shaker {

LinearImpact linear_impact(double k, double nu, double m_eff, bool clamp) {
  LinearImpact r;
  r.m_eff = m_eff;
  r.omega0 = std::sqrt(k / m_eff);
  r.zeta = nu / (2.0 * std::sqrt(k * m_eff));
  const double z = r.zeta, s = std::sqrt(1.0 - z * z);
  const double wd = r.omega0 * s;
  // delta(t) = (v0/wd) exp(-z w0 t) sin(wd t);  unclamped end: wd t = pi.
  const double pi = std::numbers::pi;
  // Force zero (k delta + nu delta' = 0) at tan(wd t) = -2 z s / (1 - 2 z^2).
  const double phase_f0 = pi - std::atan2(2.0 * z * s, 1.0 - 2.0 * z * z);
  auto vel_ratio = [&](double phase) {  // -delta'(t)/v0 at wd t = phase
    double t = phase / wd;
    return -std::exp(-z * r.omega0 * t) * (std::cos(phase) - z / s * std::sin(phase));
  };
  const double end = clamp ? phase_f0 : pi;
  r.t_c = end / wd;
  r.e = vel_ratio(end);
  // Compressive impulse = m (v0 + |v(t_f0)|): momentum change up to the moment the force turns tensile.
  r.e_compressive = vel_ratio(phase_f0);
  return r;
}

double dashpot_for_restitution(double e, double k, double m_eff, bool clamp) {
  const double crit = 2.0 * std::sqrt(k * m_eff);
  if (!clamp) {
    double L = std::log(e);
    double zeta = -L / std::sqrt(std::numbers::pi * std::numbers::pi + L * L);
    return zeta * crit;
  }
  // Clamped: e(zeta) decreases monotonically on [0, 1); bisect.
  double lo = 0, hi = 0.999;
  for (int i = 0; i < 200; ++i) {
    double mid = 0.5 * (lo + hi);
    if (linear_impact(k, mid * crit, m_eff, true).e > e) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi) * crit;
}

double sphere_mass(double density, double d) { return density * std::numbers::pi / 6.0 * d * d * d; }

}  // namespace shaker
