#pragma once
// The kernel parameters of one pair type (particle-particle or particle-wall), as resolved for a
// scene (contact_law.h). Which fields a sub-model reads is its row's schema (contact_model_table.h).

namespace shaker {

/// Kernel parameters of one pair type. Units depend on the sub-model (stated per field).
struct PairLaw {
  double k_n = 0;      ///< linear: N/m; hertz: N/m^1.5 (F = k_n delta^1.5)
  double nu_n = 0;     ///< constant dashpot: N s/m; hertz dashpot: N s/m^1.25 (F = nu_n delta^0.25 ddelta)
  double k_t = 0;      ///< spring_coulomb: N/m; mindlin: N/m^1.5 (stiffness k_t sqrt(delta))
  double mu = 0;       ///< Coulomb coefficient
  double gamma_t = 0;  ///< viscous_coulomb: N s/m
  /// Coulomb cap on a tensile normal force (F_n < 0, an unclamped dashpot's tail): mu |F_n| at 1,
  /// 0 (mu max(F_n, 0), the default) at 0. A number, not a flag, so the cap stays one multiply-select
  /// in the vectorised pair loop (-0 * F_n = +0 for F_n < 0: the default's bits).
  double tensile_cap = 0;
};

}  // namespace shaker
