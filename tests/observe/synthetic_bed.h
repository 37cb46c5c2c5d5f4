#pragma once
// A physically consistent synthetic bed cycle for the wall observers: the bed rests on the floor
// (moving with the container) until take-off, flies (floor force 0, wall force only), lands, is
// brought to the container's velocity linearly over a prescribed number of impact steps, and rests
// again. The floor force of every contact step is whatever makes the bed's momentum follow that
// velocity exactly: F_floor = M (V_k - V_{k-1}) / dt + M g - F_wall. All cycles are identical.

#include <cmath>
#include <vector>

#include "observe/synthetic_run.h"

namespace shaker::test {

struct BedCycle {
  // Windows in steps of the cycle (k = 1..spc): rest k <= takeoff, flight takeoff < k <= landing,
  // impact landing < k <= landing + impact_steps, then rest.
  long takeoff = 80, landing = 500, impact_steps = 20;
  double wall_rest = -0.1, wall_impact = -0.5, wall_flight = 0.02;  ///< side-wall force / (M g)
  double left_share = 0.6;  ///< of the side-wall tangential force on the left wall
  int floor_contacts = 50;
  double extra_floor = 0;   ///< a reporting error added to the floor force (units of M g), not to the motion

  std::vector<double> V, floor, wall;  ///< [k = 0..spc]: bed velocity after step k; forces of step k
  double u_landing = 0, Mg = 0;

  enum Window { Rest, Flight, Impact };
  Window window(long k) const {
    if (k <= takeoff) return Rest;
    if (k <= landing) return Flight;
    if (k <= landing + impact_steps) return Impact;
    return Rest;
  }

  void build(const SyntheticRun& run) {
    const RunContext& c = run.ctx;
    const long spc = c.steps_per_cycle;
    const double M = c.bed_mass, g = c.gravity, dt = c.dt;
    Mg = M * g;
    V.assign(spc + 1, 0.0), floor.assign(spc + 1, 0.0), wall.assign(spc + 1, 0.0);
    V[0] = run.container(0, 0).vy;
    for (long k = 1; k <= spc; ++k) {
      const Window w = window(k);
      wall[k] = (w == Rest ? wall_rest : w == Flight ? wall_flight : wall_impact) * Mg;
      const double vc = run.container(0, k).vy;
      if (w == Flight) {
        V[k] = V[k - 1] + (wall[k] / M - g) * dt;
        if (k == landing) u_landing = V[k] - vc;
        continue;
      }
      if (w == Impact) V[k] = vc + u_landing * (1.0 - static_cast<double>(k - landing) / impact_steps);
      else V[k] = vc;
      floor[k] = M * (V[k] - V[k - 1]) / dt + Mg - wall[k];
    }
  }

  /// Loads of step k: normal loads well inside the Coulomb bound (|fy| <= 0.5 mu |fx|).
  void loads(long k, WallLoads& l, double mu) const {
    l[Wall::Floor].fy = floor[k] + (window(k) == Flight ? 0.0 : extra_floor * Mg);
    l[Wall::Floor].contacts = window(k) == Flight ? 0 : floor_contacts;
    l[Wall::Left].fy = left_share * wall[k];
    l[Wall::Right].fy = (1 - left_share) * wall[k];
    const double n = 2 * std::abs(wall[k]) / mu + 1e-9;
    l[Wall::Left].fx = n, l[Wall::Right].fx = -n;
  }

  /// Every particle moves with the bed (rigid), positions on a lattice at the floor.
  void state(const SyntheticRun& run, long c, long k, ParticleState& s, int n = 100) const {
    const ContainerState cs = run.container(c, k);
    const double m = run.ctx.bed_mass / n;
    s.resize(n);
    for (int i = 0; i < n; ++i) {
      s.x[i] = (i % 50 + 0.5) * 1e-3, s.y[i] = cs.y + (i / 50 + 0.5) * 1e-3;
      s.vx[i] = 0, s.vy[i] = V[k], s.omega[i] = 0, s.d[i] = 1e-3, s.m[i] = m;
    }
  }
};

}  // namespace shaker::test
