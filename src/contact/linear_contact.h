#pragma once
// Closed forms of the linear spring + constant dashpot normal contact (the paper's model).
// F_n = k delta + nu d(delta)/dt on an effective mass m_eff; see shared notes, contact-mechanics.

namespace shaker {

struct LinearImpact {
  double m_eff = 0;   ///< kg
  double omega0 = 0;  ///< undamped angular frequency sqrt(k/m_eff) (rad/s)
  double zeta = 0;    ///< damping ratio nu / (2 sqrt(k m_eff))
  double t_c = 0;     ///< contact duration (s)
  double e = 0;       ///< coefficient of restitution
  double e_compressive = 0;  ///< rebound ratio of the compressive (F_n > 0) impulse: J_comp/(m v0) - 1
};

/// Impact of a linear spring-dashpot. clamp = false: the contact lasts until the overlap returns
/// to zero and the force may be tensile at the end (the textbook e = exp(-pi zeta / sqrt(1-zeta^2))).
/// clamp = true: the contact ends when the force would turn tensile (no pull).
LinearImpact linear_impact(double k, double nu, double m_eff, bool clamp);

/// The dashpot nu that gives restitution e for effective mass m_eff (inverse of linear_impact).
double dashpot_for_restitution(double e, double k, double m_eff, bool clamp);

/// Solid-sphere (or other) mass of a particle of diameter d: rho pi d^3 / 6.
double sphere_mass(double density, double d);

}  // namespace shaker
