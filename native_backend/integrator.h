#pragma once
// Velocity Verlet stages on a block of particles [i0, i1). Free functions with restrict-qualified
// arrays so the compiler may vectorise them (a lambda capturing pointers loses that information).

#include <cstddef>

namespace shaker::native {

/// v += (h/m) F; x += dt v; then F = (0, -g m), the next force pass's starting value (set here,
/// while the forces are in cache, instead of in a sweep of its own). With kPendingKick, the
/// previous step's second half kick (deferred, see NativeBackend::step) is applied first: the same
/// two additions in the same order as two separate passes, so the same bits. Returns true when
/// some particle has moved more than sqrt(limit2) from its position at the last neighbour-list
/// build.
template <bool kPendingKick>
inline bool kick_drift(std::size_t i0, std::size_t i1, double h, double dt, double* __restrict x,
                       double* __restrict y, double* __restrict vx, double* __restrict vy, double* __restrict fx,
                       double* __restrict fy, const double* __restrict im, const double* __restrict m, double g,
                       const double* __restrict xr, const double* __restrict yr, double limit2) {
  int moved = 0;  // integer OR: vectorises, unlike a max over doubles without fast-math
  for (std::size_t i = i0; i < i1; ++i) {
    if constexpr (kPendingKick) {
      vx[i] += h * fx[i] * im[i];
      vy[i] += h * fy[i] * im[i];
    }
    vx[i] += h * fx[i] * im[i];
    vy[i] += h * fy[i] * im[i];
    fx[i] = 0, fy[i] = -g * m[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    const double dx = x[i] - xr[i], dy = y[i] - yr[i];
    moved |= dx * dx + dy * dy > limit2;
  }
  return moved != 0;
}

/// v += (h/m) F.
inline void kick(std::size_t i0, std::size_t i1, double h, double* __restrict vx, double* __restrict vy,
                 const double* __restrict fx, const double* __restrict fy, const double* __restrict im) {
  for (std::size_t i = i0; i < i1; ++i) {
    vx[i] += h * fx[i] * im[i];
    vy[i] += h * fy[i] * im[i];
  }
}

/// omega += (h/I) torque, twice with kPendingKick (the deferred half kick first); with kReset,
/// then torque = 0 (see kick_drift).
template <bool kPendingKick, bool kReset>
inline void kick_rotation(std::size_t i0, std::size_t i1, double h, double* __restrict w, double* __restrict tq,
                          const double* __restrict iI) {
  for (std::size_t i = i0; i < i1; ++i) {
    if constexpr (kPendingKick) w[i] += h * tq[i] * iI[i];
    w[i] += h * tq[i] * iI[i];
    if constexpr (kReset) tq[i] = 0;
  }
}

}  // namespace shaker::native
