#pragma once
// Normal springs: the elastic part of the normal force, a pure function of the overlap delta (m,
// > 0 in contact). One specialisation of NormalKernel per NormalModel row of the table; the
// native force pass and the closed-form impact integrator (contact_law.cpp) both call these.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "contact/contact_model.h"
#include "contact/pair_law.h"

namespace shaker {

template <NormalModel>
struct NormalKernel;

/// F = k_n delta (the paper).
template <>
struct NormalKernel<NormalModel::Linear> {
  static constexpr NormalModel kModel = NormalModel::Linear;
  static double spring(double delta, const PairLaw& p) { return p.k_n * delta; }
  /// The overlap an integrator's trial stage evaluates the law at: a linear spring continues
  /// below zero overlap (an RK4 stage may step past the end of the contact).
  static double integration_overlap(double d) { return d; }
  /// Undamped contact time (s) at impact speed v0 (m/s) for an effective mass m_eff (kg): pi/omega_0.
  static double undamped_contact_time(double m_eff, double k_n, double /*v0*/) {
    return std::numbers::pi * std::sqrt(m_eff / k_n);
  }
};

/// F = k_n delta^1.5 (Hertz, with the stiffness k_n in N/m^1.5).
template <>
struct NormalKernel<NormalModel::Hertz> {
  static constexpr NormalModel kModel = NormalModel::Hertz;
  static double spring(double delta, const PairLaw& p) {
    const double sq = std::sqrt(delta);
    return p.k_n * delta * sq;
  }
  /// delta^1.5 is not defined below zero overlap: an integrator's trial stage past the end of the
  /// contact sees none.
  static double integration_overlap(double d) { return std::max(d, 0.0); }
  /// Undamped Hertz contact time 3.2145 (m_eff/k_n)^(2/5) v0^(-1/5) (s).
  static double undamped_contact_time(double m_eff, double k_n, double v0) {
    return 3.2145 * std::pow(m_eff / k_n, 0.4) * std::pow(v0, -0.2);
  }
};

}  // namespace shaker
