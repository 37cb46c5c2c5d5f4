#pragma once
// Test support for the observers: drives them exactly as the runner does (src/run/run.cpp):
// begin(ctx); for every measured cycle c and every step k = 0..spc-1, first the frames scheduled
// at step_in_cycle = k (floor(j spc / F), state after k steps of the cycle), then the step itself
// (on_step with step_in_cycle = k + 1, loads only for observers that need them); finally one frame
// with cycle = measure_cycles, step_in_cycle = 0. The test supplies the loads of each step and the
// particle state at each frame.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "observe/observer.h"

namespace shaker::test {

struct SyntheticRun {
  RunContext ctx;
  /// Loads of step k (1..spc) of cycle c.
  std::function<void(long c, long k, WallLoads&)> loads = [](long, long, WallLoads&) {};
  /// Particle state after k steps of cycle c (k = 0: the start of the cycle), lab frame.
  std::function<void(long c, long k, ParticleState&)> state = [](long, long, ParticleState&) {};

  /// An extra container displacement (m) on top of a sin(omega t), e.g. to test the container frame.
  std::function<double(long c, long k)> container_offset = [](long, long) { return 0.0; };

  double time(long c, long k) const { return (c * ctx.steps_per_cycle + k) * ctx.dt; }
  ContainerState container(long c, long k) const {
    const double t = time(c, k);
    return {ctx.amplitude * std::sin(ctx.omega * t) + container_offset(c, k),
            ctx.amplitude * ctx.omega * std::cos(ctx.omega * t)};
  }

  void drive(const std::vector<Observer*>& obs) const {
    for (Observer* o : obs) o->begin(ctx);
    const long spc = ctx.steps_per_cycle;
    std::vector<std::vector<long>> sched;
    for (Observer* o : obs) {
      std::vector<long> v;
      for (int j = 0; j < o->frames_per_cycle(); ++j)
        v.push_back(static_cast<long>(std::floor(static_cast<double>(j) * spc / o->frames_per_cycle())));
      sched.push_back(v);
    }
    ParticleState st;
    auto frames = [&](long c, long k, bool final_frame) {
      bool read = false;
      for (std::size_t i = 0; i < obs.size(); ++i) {
        bool wants = final_frame ? !sched[i].empty()
                                 : std::find(sched[i].begin(), sched[i].end(), k) != sched[i].end();
        if (!wants) continue;
        if (!read) state(c, k, st), read = true;
        Frame f;
        f.cycle = c;
        f.step_in_cycle = k;
        f.t = time(c, k);
        f.phase = spc > 0 ? 2 * std::numbers::pi * k / spc : 0;
        f.container = container(c, k);
        f.state = &st;
        obs[i]->on_frame(f);
      }
    };
    WallLoads wl;
    for (long c = 0; c < ctx.measure_cycles; ++c) {
      for (long k = 0; k < spc; ++k) {
        frames(c, k, false);
        wl.clear();
        loads(c, k + 1, wl);
        StepSample s;
        s.cycle = c;
        s.step_in_cycle = k + 1;
        s.t = time(c, k + 1);
        s.phase = 2 * std::numbers::pi * (k + 1) / spc;
        if (s.phase >= 2 * std::numbers::pi) s.phase -= 2 * std::numbers::pi;
        s.container = container(c, k + 1);
        for (Observer* o : obs) {
          s.loads = o->needs_wall_loads() ? &wl : nullptr;
          o->on_step(s);
        }
      }
    }
    if (ctx.measure_cycles > 0 && spc > 0) frames(ctx.measure_cycles, 0, true);
  }
};

/// Table 1 geometry and vibration in SI: d = 1 mm, W = 50 d, f = 20 Hz, a = 1 mm (Gamma = 1.61).
inline RunContext table1_context(long spc, int cycles, double bed_mass = 1e-3) {
  RunContext c;
  c.steps_per_cycle = spc;
  c.period = 0.05;
  c.dt = c.period / spc;
  c.omega = 2 * std::numbers::pi / c.period;
  c.amplitude = 1e-3;
  c.d_mean = 1e-3;
  c.width = 50e-3;
  c.bed_mass = bed_mass;
  c.gravity = 9.81;
  c.mu_pw = 0.5;
  c.settled_height = 25e-3;
  c.measure_cycles = cycles;
  return c;
}

/// Lab-frame state from container-frame positions (x, y) and a common container state.
inline void fill_state(ParticleState& s, const std::vector<double>& x, const std::vector<double>& y,
                       const ContainerState& cs, double d = 1e-3, double m = 1e-6) {
  s.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    s.x[i] = x[i], s.y[i] = y[i] + cs.y, s.vx[i] = 0, s.vy[i] = cs.vy, s.omega[i] = 0, s.d[i] = d, s.m[i] = m;
  }
}

/// A jittered square lattice of spacing d filling [0, W] x [0, H] (container frame).
inline void lattice(double W, double H, double d, std::uint32_t seed, std::vector<double>& x, std::vector<double>& y) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jit(-0.3 * d, 0.3 * d);
  x.clear(), y.clear();
  const int nx = static_cast<int>(std::lround(W / d)), ny = static_cast<int>(std::lround(H / d));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) x.push_back((i + 0.5) * d + jit(rng)), y.push_back((j + 0.5) * d + jit(rng));
}

}  // namespace shaker::test
