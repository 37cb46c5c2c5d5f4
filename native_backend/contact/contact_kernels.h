#pragma once
// Pure contact kernels of the native backend: (kinematics, parameters, history) -> force.
// Resolved per run into a template instantiation of the force pass: no virtual call and no
// string compare per contact. Sign conventions: n points from the partner to this particle,
// t = z x n; delta > 0 is overlap; vn = (v_i - v_j).n (> 0 when separating); ut is the slip of
// the contact point along t. The force on this particle is Fn n + Ft t, its torque -R Ft.

#include <cmath>

#include "contact/contact_law.h"

namespace shaker::native {

/// Normal force magnitude (along n, positive = repulsive).
template <NormalRole N, bool Clamp>
inline double normal_force(double delta, double vn, const PairLaw& p) {
  double f;
  if constexpr (N == NormalRole::Linear) {
    f = p.k_n * delta - p.nu_n * vn;  // F = k delta + nu d(delta)/dt, d(delta)/dt = -vn
  } else {
    double sq = std::sqrt(delta);
    f = p.k_n * delta * sq - p.nu_n * std::sqrt(sq) * vn;
  }
  if constexpr (Clamp) f = f > 0 ? f : 0;
  return f;
}

/// Tangential force along t. `xi` is the stored tangential spring elongation (m) along the
/// current tangent: in 2D the tangent plane is a line, so a scalar carried along t already
/// "rotates with the contact". Cundall-Strack: xi accumulates the slip; at the Coulomb limit
/// |Ft| = mu max(Fn, 0) the spring is rescaled to the limit (the slider takes the rest).
template <TangentialRole T>
inline double tangential_force(double ut, double fn, double delta, double dt, double& xi, const PairLaw& p) {
  const double cap = p.mu * (fn > 0 ? fn : 0);
  if constexpr (T == TangentialRole::SpringCoulomb || T == TangentialRole::Mindlin) {
    double kt = p.k_t;
    if constexpr (T == TangentialRole::Mindlin) kt *= std::sqrt(delta);
    xi += ut * dt;
    // Selects, not a branch: whether a contact slides changes unpredictably from step to step,
    // and a mispredicted branch here costs more than the division it would skip.
    const double ft_spring = -kt * xi;
    const double ft_cap = std::copysign(cap, ft_spring);
    const double xi_cap = kt > 0 ? -ft_cap / kt : 0;
    const bool slide = std::abs(ft_spring) > cap;
    xi = slide ? xi_cap : xi;
    return slide ? ft_cap : ft_spring;
  } else if constexpr (T == TangentialRole::ViscousCoulomb) {
    double ft = -p.gamma_t * ut;
    return std::abs(ft) > cap ? std::copysign(cap, ft) : ft;
  } else {
    (void)ut, (void)delta, (void)dt, (void)xi, (void)cap;
    return 0;
  }
}

}  // namespace shaker::native
