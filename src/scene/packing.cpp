#include "scene/packing.h"

#include <cmath>

namespace shaker {

std::uint64_t Rng::next() {
  std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double Rng::uniform(double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1.0p-53);
}

std::vector<ParticleInit> initial_particles(const Scene& s) {
  if (!s.particles.list.empty()) return s.particles.list;
  Rng rng(s.seed);
  const double W = s.container.width, dmax = s.particles.d_max, pitch = 1.05 * dmax;
  const int cols = static_cast<int>(std::floor(W / pitch));
  const double x0 = 0.5 * (W - (cols - 1) * pitch);
  const double jitter = 0.5 * (pitch - dmax);
  const double v_jitter = 0.02 * std::sqrt(s.gravity * s.particles.d_mean());
  std::vector<ParticleInit> out;
  out.reserve(static_cast<std::size_t>(s.particles.count));
  for (int i = 0; i < s.particles.count; ++i) {
    ParticleInit p;
    int row = i / cols, col = i % cols;
    p.d = s.particles.d_min == s.particles.d_max ? s.particles.d_min : rng.uniform(s.particles.d_min, s.particles.d_max);
    p.x = x0 + col * pitch + rng.uniform(-jitter, jitter);
    p.y = 0.5 * pitch + row * pitch;
    p.vx = rng.uniform(-v_jitter, v_jitter);
    p.vy = rng.uniform(-v_jitter, v_jitter);
    out.push_back(p);
  }
  return out;
}

}  // namespace shaker
