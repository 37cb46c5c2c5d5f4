#pragma once
// Tangential laws: the force along t from the slip ut of the contact point (m/s), the normal force
// fn (N, for the Coulomb cap mu max(fn, 0)), the overlap delta (m) and the step dt (s), with the
// contact's history `xi` (kHistorySize doubles: the spring elongation in m along the current
// tangent; in 2D the tangent plane is a line, so a scalar carried along t already "rotates with
// the contact"). One specialisation of TangentialKernel per TangentialModel row of the table;
// kHistorySize must equal the row's history_size (checked in kernel_dispatch.h).

#include <cmath>

#include "contact/contact_model.h"
#include "contact/pair_law.h"

namespace shaker {

template <TangentialModel>
struct TangentialKernel;

namespace tangential_detail {

/// Cundall-Strack: xi accumulates the slip; at the Coulomb limit |Ft| = mu max(Fn, 0) the spring
/// is rescaled to the limit (the slider takes the rest).
inline double spring_slider(double kt, double ut, double fn, double dt, double& xi, const PairLaw& p) {
  const double cap = p.mu * (fn > 0 ? fn : -p.tensile_cap * fn);
  xi += ut * dt;
  // Selects, not a branch: whether a contact slides changes unpredictably from step to step,
  // and a mispredicted branch here costs more than the division it would skip.
  const double ft_spring = -kt * xi;
  const double ft_cap = std::copysign(cap, ft_spring);
  const double xi_cap = kt > 0 ? -ft_cap / kt : 0;
  const bool slide = std::abs(ft_spring) > cap;
  xi = slide ? xi_cap : xi;
  return slide ? ft_cap : ft_spring;
}

}  // namespace tangential_detail

/// Linear spring k_t (N/m) in series with a Coulomb slider (the paper).
template <>
struct TangentialKernel<TangentialModel::SpringCoulomb> {
  static constexpr TangentialModel kModel = TangentialModel::SpringCoulomb;
  static constexpr int kHistorySize = 1;
  static double force(double ut, double fn, double /*delta*/, double dt, double& xi, const PairLaw& p) {
    return tangential_detail::spring_slider(p.k_t, ut, fn, dt, xi, p);
  }
};

/// Spring of stiffness k_t sqrt(delta) (Mindlin: proportional to the contact radius) in series
/// with a Coulomb slider.
template <>
struct TangentialKernel<TangentialModel::Mindlin> {
  static constexpr TangentialModel kModel = TangentialModel::Mindlin;
  static constexpr int kHistorySize = 1;
  static double force(double ut, double fn, double delta, double dt, double& xi, const PairLaw& p) {
    double kt = p.k_t;
    kt *= std::sqrt(delta);
    return tangential_detail::spring_slider(kt, ut, fn, dt, xi, p);
  }
};

/// F_t = -gamma_t ut capped at mu max(Fn, 0), no spring (Haff-Werner).
template <>
struct TangentialKernel<TangentialModel::ViscousCoulomb> {
  static constexpr TangentialModel kModel = TangentialModel::ViscousCoulomb;
  static constexpr int kHistorySize = 0;
  static double force(double ut, double fn, double /*delta*/, double /*dt*/, double& /*xi*/, const PairLaw& p) {
    const double cap = p.mu * (fn > 0 ? fn : -p.tensile_cap * fn);
    double ft = -p.gamma_t * ut;
    return std::abs(ft) > cap ? std::copysign(cap, ft) : ft;
  }
};

/// Frictionless: no tangential force, no torque.
template <>
struct TangentialKernel<TangentialModel::None> {
  static constexpr TangentialModel kModel = TangentialModel::None;
  static constexpr int kHistorySize = 0;
  static double force(double, double, double, double, double&, const PairLaw&) { return 0; }
};

}  // namespace shaker

namespace shaker {

/// Whether a tangential law applies a force (and so a torque), and whether it keeps history.
template <TangentialModel T>
inline constexpr bool kTangentialForce = T != TangentialModel::None;
template <TangentialModel T>
inline constexpr bool kTangentialHistory = TangentialKernel<T>::kHistorySize > 0;

}  // namespace shaker
