#include "scene/packing.h"

#include <cmath>
#include <string>

#include "scene/side_wall_frame.h"
#include "util/spec_error.h"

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

namespace {

/// A container with a leaning wall: each row holds the lattice points whose discs clear both walls
/// at the row's height (a wall leaning by theta needs (r + jitter) / cos theta of horizontal room),
/// centred between them; rows are filled from the floor up as in the vertical container.
std::vector<ParticleInit> tilted_lattice(const Scene& s) {
  Rng rng(s.seed);
  const ContainerSpec& c = s.container;
  const double dmax = s.particles.d_max, pitch = 1.05 * dmax, jitter = 0.5 * (pitch - dmax);
  const double v_jitter = 0.02 * std::sqrt(s.gravity * s.particles.d_mean());
  const double room_l = (0.5 * dmax + jitter) / std::cos(c.tilt_left), room_r = (0.5 * dmax + jitter) / std::cos(c.tilt_right);
  std::vector<ParticleInit> out;
  out.reserve(static_cast<std::size_t>(s.particles.count));
  for (int row = 0; static_cast<int>(out.size()) < s.particles.count; ++row) {
    const double y = 0.5 * pitch + row * pitch;
    const double xl = left_face_x(c, y) + room_l, xr = right_face_x(c, y) - room_r;
    if (!(xr >= xl))
      throw SpecError("/container/wall_tilt_deg", "the walls lean inward so far that row " + std::to_string(row + 1) +
                                                      " of the initial lattice has no room (" + std::to_string(out.size()) + " of " +
                                                      std::to_string(s.particles.count) + " particles placed): lean them less or use fewer particles");
    const int cols = static_cast<int>(std::floor((xr - xl) / pitch)) + 1;
    const double x0 = 0.5 * (xl + xr) - 0.5 * (cols - 1) * pitch;
    for (int col = 0; col < cols && static_cast<int>(out.size()) < s.particles.count; ++col) {
      ParticleInit p;
      p.d = s.particles.d_min == s.particles.d_max ? s.particles.d_min : rng.uniform(s.particles.d_min, s.particles.d_max);
      p.x = x0 + col * pitch + rng.uniform(-jitter, jitter);
      p.y = y;
      p.vx = rng.uniform(-v_jitter, v_jitter);
      p.vy = rng.uniform(-v_jitter, v_jitter);
      out.push_back(p);
    }
  }
  return out;
}

/// Touching discs of one diameter d on a triangular lattice between vertical walls: rows of
/// n = floor(W/d) and n - 1 discs in turn (the shorter rows sit in the hollows of the longer),
/// centred between the walls, rows d √3/2 apart from d/2 above the floor. No disc overlaps another
/// or a wall; the only randomness is the seeded velocity jitter, so seeds differ once shaken.
std::vector<ParticleInit> triangular_lattice(const Scene& s) {
  Rng rng(s.seed);
  const double d = s.particles.d_min, W = s.container.width;
  const int n_long = static_cast<int>(std::floor(W / d * (1 + 1e-12)));
  const double dy = d * std::sqrt(3.0) / 2;
  const double v_jitter = 0.02 * std::sqrt(s.gravity * d);
  std::vector<ParticleInit> out;
  out.reserve(static_cast<std::size_t>(s.particles.count));
  for (int row = 0; static_cast<int>(out.size()) < s.particles.count; ++row) {
    const int n = row % 2 == 0 ? n_long : n_long - 1;
    const double x0 = 0.5 * W - 0.5 * (n - 1) * d;
    for (int col = 0; col < n && static_cast<int>(out.size()) < s.particles.count; ++col) {
      ParticleInit p;
      p.d = d;
      p.x = x0 + col * d;
      p.y = 0.5 * d + row * dy;
      p.vx = rng.uniform(-v_jitter, v_jitter);
      p.vy = rng.uniform(-v_jitter, v_jitter);
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace

std::vector<ParticleInit> initial_particles(const Scene& s) {
  if (!s.particles.list.empty()) return s.particles.list;
  if (s.particles.packing == ParticleSpec::Packing::Triangular) return triangular_lattice(s);
  if (s.container.present && s.container.tilted()) return tilted_lattice(s);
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
