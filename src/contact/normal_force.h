#pragma once
// The normal force of a contact: the spring of the normal sub-model plus the dashpot of the
// damping sub-model, optionally clamped at >= 0 (no pull). The one expression of the normal law:
// the native force pass and the impact integrator of the calibration (contact_law.cpp) call it.

#include "contact/damping_kernels.h"
#include "contact/normal_kernels.h"

namespace shaker {

/// Normal force magnitude (N, positive = repulsive) at overlap delta (m) and overlap rate
/// ddelta = d(delta)/dt (m/s). In the force pass ddelta = -vn, vn the normal relative velocity
/// (> 0 separating): spring + dashpot(-vn) has the bits of spring - dashpot(vn), since a product
/// with a negated factor is the negated product and a + (-b) is a - b, exactly.
template <NormalModel N, DampingModel D, bool Clamp>
inline double normal_force(double delta, double ddelta, const PairLaw& p) {
  double f = NormalKernel<N>::spring(delta, p) + DampingKernel<D>::dashpot(delta, ddelta, p);
  if constexpr (Clamp) f = f > 0 ? f : 0;
  return f;
}

}  // namespace shaker
