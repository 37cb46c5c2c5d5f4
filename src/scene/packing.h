#pragma once
// The deterministic, seeded initial packing shared by both backends: same particles, same order.

#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace shaker {

/// The explicit list, or a generated lattice: by default a loose one (diameters uniform in
/// [d_min, d_max], pitch 1.05 d_max, rows filled left to right from the floor up, a small seeded
/// jitter in x and in velocity to break the lattice's symmetry); with `packing: triangular` touching
/// discs of one diameter on a triangular lattice. Container frame (floor at y = 0, left wall at x = 0).
std::vector<ParticleInit> initial_particles(const Scene& scene);

/// Reproducible across platforms (std distributions are not): SplitMix64 + uniform from raw bits.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next();
  double uniform(double lo, double hi);  ///< [lo, hi)
 private:
  std::uint64_t s_;
};

}  // namespace shaker
