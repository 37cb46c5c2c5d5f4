#pragma once
// Velocity Verlet stages on a block of particles [i0, i1). Free functions taking the particle
// arrays as a ParticleView by value (restrict-qualified members) so the compiler may vectorise
// them (a lambda capturing pointers, or a view through a reference, loses that information).

#include <cstddef>

#include "native_backend/particle_arrays.h"

namespace shaker::native {

/// Whether (x, y) lies more than sqrt(limit2) from (x0, y0): the move tests of the neighbour list
/// and the inner pair list, one expression wherever they are made, so the same answer to the bit.
inline bool moved_beyond(double x, double y, double x0, double y0, double limit2) {
  const double dx = x - x0, dy = y - y0;
  return dx * dx + dy * dy > limit2;
}

/// v += (h/m) F; x += dt v; with kSpin, omega += (h/I) torque; then the force record is set to
/// the next force pass's starting value (0, -g m, 0), whole (set here, while the forces are in
/// cache, instead of in a sweep of its own). With kPendingKick, the previous step's second half
/// kick (deferred, see NativeBackend::step) is applied first: the same two additions in the same
/// order as two separate passes, so the same bits. Returns bit 0 set when some particle has moved
/// more than sqrt(limit2) from its position at the last neighbour-list build (xr, yr), bit 1 when
/// one has moved more than sqrt(inner_limit2) from its position when the inner pair list was made
/// (xs, ys). Without kOuterTest the first test is not made (bit 0 never set): for a caller that
/// knows no particle can have moved that far (see InnerPairList::bounds_outer_move).
template <bool kPendingKick, bool kSpin, bool kOuterTest = true>
inline int kick_drift(std::size_t i0, std::size_t i1, double h, double dt, ParticleView p, double g,
                      const double* __restrict xr, const double* __restrict yr, double limit2,
                      const double* __restrict xs, const double* __restrict ys, double inner_limit2) {
  int moved = 0, moved_inner = 0;  // integer OR: vectorises, unlike a max over doubles without fast-math
  for (std::size_t i = i0; i < i1; ++i) {
    const double fx = p.f[i].x, fy = p.f[i].y, tq = p.f[i].t;
    if constexpr (kPendingKick) {
      p.vx[i] += h * fx * p.inv_m[i];
      p.vy[i] += h * fy * p.inv_m[i];
      if constexpr (kSpin) p.w[i] += h * tq * p.inv_I[i];
    }
    p.vx[i] += h * fx * p.inv_m[i];
    p.vy[i] += h * fy * p.inv_m[i];
    if constexpr (kSpin) p.w[i] += h * tq * p.inv_I[i];
    p.f[i] = ForceTorque{0, -g * p.m[i], 0, 0};
    p.x[i] += dt * p.vx[i];
    p.y[i] += dt * p.vy[i];
    if constexpr (kOuterTest) moved |= moved_beyond(p.x[i], p.y[i], xr[i], yr[i], limit2);
    moved_inner |= moved_beyond(p.x[i], p.y[i], xs[i], ys[i], inner_limit2);
  }
  return (moved != 0 ? 1 : 0) | (moved_inner != 0 ? 2 : 0);
}

/// Whether some particle of [i0, i1) is more than sqrt(limit2) from (xr, yr): kick_drift's first
/// test, alone.
inline bool moved_past(std::size_t i0, std::size_t i1, const double* __restrict x, const double* __restrict y,
                       const double* __restrict xr, const double* __restrict yr, double limit2) {
  int moved = 0;
  for (std::size_t i = i0; i < i1; ++i) moved |= moved_beyond(x[i], y[i], xr[i], yr[i], limit2);
  return moved != 0;
}

/// v += (h/m) F.
inline void kick(std::size_t i0, std::size_t i1, double h, ParticleView p) {
  for (std::size_t i = i0; i < i1; ++i) {
    p.vx[i] += h * p.f[i].x * p.inv_m[i];
    p.vy[i] += h * p.f[i].y * p.inv_m[i];
  }
}

/// omega += (h/I) torque.
inline void kick_rotation(std::size_t i0, std::size_t i1, double h, ParticleView p) {
  for (std::size_t i = i0; i < i1; ++i) p.w[i] += h * p.f[i].t * p.inv_I[i];
}

}  // namespace shaker::native
