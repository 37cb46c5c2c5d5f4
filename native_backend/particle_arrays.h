#pragma once
// Hot particle state of the native backend: structure of arrays, double precision, SI.
// Index = slot: spawn order at the start, re-sorted by space every native.sort_interval list
// rebuilds (spatial_order.h); the backend maps slots back to spawn ids for observers.

#include <array>
#include <vector>

namespace shaker::native {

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
};

}  // namespace shaker::native
