#pragma once
// Hot particle state of the native backend: structure of arrays, double precision, SI, but for
// the force and torque, one record a particle. Index = slot: spawn order at the start, re-sorted
// by space every native.sort_interval list rebuilds (spatial_order.h); the backend maps slots back
// to spawn ids for observers.

#include <array>
#include <type_traits>
#include <vector>

namespace shaker::native {

/// The force (N) and torque (N m) on one particle in the current step, in one 32-byte record: the
/// pair pass adds a contact's three components to a particle in one vector operation (the same
/// three additions, so the same bits as three arrays), where three arrays took three scalar
/// read-modify-writes at scattered addresses.
struct alignas(32) ForceTorque {
  double x = 0, y = 0, t = 0;
  double unused = 0;  ///< pads the record to a vector's width
};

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
  std::conditional_t<std::is_const_v<T>, const ForceTorque, ForceTorque>* __restrict f;
  const double* __restrict r;
  const double* __restrict inv_m;
  const double* __restrict inv_I;
  const double* __restrict m;
};
using ParticleView = ParticleSpan<double>;
using ConstParticleView = ParticleSpan<const double>;

struct ParticleArrays {
  std::vector<double> x, y, vx, vy, w;   ///< position (m), velocity (m/s), angular velocity (rad/s)
  std::vector<ForceTorque> f;            ///< force and torque of the current step
  std::vector<double> r, inv_m, inv_I;   ///< radius (m), 1/mass, 1/moment of inertia
  std::vector<double> m;                 ///< mass (kg), for reporting
  std::size_t size() const { return x.size(); }
  /// Every per-particle array of doubles: with f, what a resize or a re-sort must touch.
  std::array<std::vector<double>*, 9> all() { return {&x, &y, &vx, &vy, &w, &r, &inv_m, &inv_I, &m}; }
  void resize(std::size_t n) {
    for (auto* v : all()) v->assign(n, 0.0);
    f.assign(n, ForceTorque{});
  }
  ParticleView view() {
    return {x.data(), y.data(), vx.data(), vy.data(), w.data(), f.data(), r.data(), inv_m.data(), inv_I.data(), m.data()};
  }
  ConstParticleView view() const {
    return {x.data(), y.data(), vx.data(), vy.data(), w.data(), f.data(), r.data(), inv_m.data(), inv_I.data(), m.data()};
  }
};

}  // namespace shaker::native
