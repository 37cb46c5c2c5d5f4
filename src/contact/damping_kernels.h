#pragma once
// Normal dashpots: the dissipative part of the normal force, a pure function of the overlap delta
// (m) and its rate d(delta)/dt (m/s, > 0 while approaching). One specialisation of DampingKernel
// per DampingModel row of the table; the force pass and the impact integrator both call these.

#include <cmath>

#include "contact/contact_model.h"
#include "contact/pair_law.h"

namespace shaker {

template <DampingModel>
struct DampingKernel;

/// F = nu_n d(delta)/dt with a constant nu_n (N s/m; the paper): e depends on the pair's mass.
template <>
struct DampingKernel<DampingModel::ConstantDashpot> {
  static constexpr DampingModel kModel = DampingModel::ConstantDashpot;
  static double dashpot(double /*delta*/, double ddelta, const PairLaw& p) { return p.nu_n * ddelta; }
};

/// F = nu_n delta^(1/4) d(delta)/dt (N s/m^1.25): with a Hertzian spring, a restitution that does
/// not depend on the impact speed (Kuwabara-Kono form, the damping scaled as sqrt(dF/d delta)).
template <>
struct DampingKernel<DampingModel::HertzDashpot> {
  static constexpr DampingModel kModel = DampingModel::HertzDashpot;
  static double dashpot(double delta, double ddelta, const PairLaw& p) {
    return p.nu_n * std::sqrt(std::sqrt(delta)) * ddelta;
  }
};

}  // namespace shaker
