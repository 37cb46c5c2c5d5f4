#pragma once
// Velocity Verlet stages on a block of particles [i0, i1). Free functions taking the particle
// arrays as a ParticleView by value (restrict-qualified members) so the compiler may vectorise
// them (a lambda capturing pointers, or a view through a reference, loses that information).

#include <cstddef>

#include "native_backend/particle_arrays.h"

namespace shaker::native {

/// v += (h/m) F; x += dt v; then F = (0, -g m), the next force pass's starting value (set here,
/// while the forces are in cache, instead of in a sweep of its own). With kPendingKick, the
/// previous step's second half kick (deferred, see NativeBackend::step) is applied first: the same
/// two additions in the same order as two separate passes, so the same bits. Returns true when
/// some particle has moved more than sqrt(limit2) from its position at the last neighbour-list
/// build (xr, yr).
template <bool kPendingKick>
inline bool kick_drift(std::size_t i0, std::size_t i1, double h, double dt, ParticleView p, double g,
                       const double* __restrict xr, const double* __restrict yr, double limit2) {
  int moved = 0;  // integer OR: vectorises, unlike a max over doubles without fast-math
  for (std::size_t i = i0; i < i1; ++i) {
    if constexpr (kPendingKick) {
      p.vx[i] += h * p.fx[i] * p.inv_m[i];
      p.vy[i] += h * p.fy[i] * p.inv_m[i];
    }
    p.vx[i] += h * p.fx[i] * p.inv_m[i];
    p.vy[i] += h * p.fy[i] * p.inv_m[i];
    p.fx[i] = 0, p.fy[i] = -g * p.m[i];
    p.x[i] += dt * p.vx[i];
    p.y[i] += dt * p.vy[i];
    const double dx = p.x[i] - xr[i], dy = p.y[i] - yr[i];
    moved |= dx * dx + dy * dy > limit2;
  }
  return moved != 0;
}

/// v += (h/m) F.
inline void kick(std::size_t i0, std::size_t i1, double h, ParticleView p) {
  for (std::size_t i = i0; i < i1; ++i) {
    p.vx[i] += h * p.fx[i] * p.inv_m[i];
    p.vy[i] += h * p.fy[i] * p.inv_m[i];
  }
}

/// omega += (h/I) torque, twice with kPendingKick (the deferred half kick first); with kReset,
/// then torque = 0 (see kick_drift).
template <bool kPendingKick, bool kReset>
inline void kick_rotation(std::size_t i0, std::size_t i1, double h, ParticleView p) {
  for (std::size_t i = i0; i < i1; ++i) {
    if constexpr (kPendingKick) p.w[i] += h * p.tq[i] * p.inv_I[i];
    p.w[i] += h * p.tq[i] * p.inv_I[i];
    if constexpr (kReset) p.tq[i] = 0;
  }
}

}  // namespace shaker::native
