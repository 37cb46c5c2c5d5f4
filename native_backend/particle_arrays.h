#pragma once
// Hot particle state of the native backend: structure of arrays, double precision, SI.
// Index = slot: spawn order at the start, re-sorted by space every native.sort_interval list
// rebuilds (spatial_order.h); the backend maps slots back to spawn ids for observers.

#include <array>
#include <vector>

namespace shaker::native {

/// The arrays' data, restrict-qualified, for the hot loops: the one place where they are unpacked.
/// Take it BY VALUE: GCC (12) honours `restrict` on the members of a struct parameter passed by
/// value, so the loops vectorise without run-time alias checks, but not through a reference to
/// one. Without it the kick-drift sweep (ten arrays) would need dozens of run-time alias checks,
/// more than GCC versions a loop for (10), and would not vectorise.
/// T is double, or const double for a read-only view.
template <class T>
struct ParticleSpan {
  T* __restrict x;
  T* __restrict y;
  T* __restrict vx;
  T* __restrict vy;
  T* __restrict w;
  T* __restrict fx;
  T* __restrict fy;
  T* __restrict tq;
  const double* __restrict r;
  const double* __restrict inv_m;
  const double* __restrict inv_I;
  const double* __restrict m;
};
using ParticleView = ParticleSpan<double>;
using ConstParticleView = ParticleSpan<const double>;

struct ParticleArrays {
  std::vector<double> x, y, vx, vy, w;   ///< position (m), velocity (m/s), angular velocity (rad/s)
  std::vector<double> fx, fy, tq;        ///< force (N) and torque (N m) of the current step
  std::vector<double> r, inv_m, inv_I;   ///< radius (m), 1/mass, 1/moment of inertia
  std::vector<double> m;                 ///< mass (kg), for reporting
  std::size_t size() const { return x.size(); }
  /// Every per-particle array: what a resize or a re-sort must touch.
  std::array<std::vector<double>*, 12> all() { return {&x, &y, &vx, &vy, &w, &fx, &fy, &tq, &r, &inv_m, &inv_I, &m}; }
  void resize(std::size_t n) {
    for (auto* v : all()) v->assign(n, 0.0);
  }
  ParticleView view() {
    return {x.data(), y.data(), vx.data(), vy.data(), w.data(), fx.data(), fy.data(), tq.data(),
            r.data(), inv_m.data(), inv_I.data(), m.data()};
  }
  ConstParticleView view() const {
    return {x.data(), y.data(), vx.data(), vy.data(), w.data(), fx.data(), fy.data(), tq.data(),
            r.data(), inv_m.data(), inv_I.data(), m.data()};
  }
};

}  // namespace shaker::native
