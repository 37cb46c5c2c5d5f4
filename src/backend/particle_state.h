#pragma once
// Particle state as both backends report it: structure of arrays, SI, container frame NOT applied
// (lab frame; the container's own displacement is in ContainerState). Index = spawn order.

#include <vector>

namespace shaker {

struct ParticleState {
  std::vector<double> x, y;       ///< centre (m), lab frame
  std::vector<double> vx, vy;     ///< velocity (m/s), lab frame
  std::vector<double> omega;      ///< angular velocity (rad/s), counter-clockwise positive
  std::vector<double> d;          ///< diameter (m)
  std::vector<double> m;          ///< mass (kg)
  /// Tangential force of the side walls on the disc, along the wall, positive up the wall (N): the
  /// force of Fig. 4 per disc. Filled only while Backend::report_wall_tangential(true); else empty.
  std::vector<double> wall_tangential;
  void resize(std::size_t n) {
    x.resize(n), y.resize(n), vx.resize(n), vy.resize(n), omega.resize(n), d.resize(n), m.resize(n);
  }
  std::size_t size() const { return x.size(); }
};

struct ContainerState {
  double y = 0;   ///< vertical displacement of the container (m); the floor is at y, walls at x = 0, W
  double vy = 0;  ///< its velocity (m/s)
};

}  // namespace shaker
