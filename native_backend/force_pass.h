#pragma once
// The force pass of one step, in two parts that each thread runs on its own block of rows:
// particle pairs from the neighbour list (written to that thread's force buffer), then the walls
// (per particle, no write conflicts). Instantiated once per (normal role, tangential role, clamp,
// wall-load recording) combination; the choice is made once per step outside the loops
// (see NativeBackend::compute_forces).

#include <cstdint>

#include "backend/wall_loads.h"
#include "native_backend/contact/contact_kernels.h"
#include "native_backend/neighbour_list.h"
#include "native_backend/particle_arrays.h"

namespace shaker::native {

/// Geometry of the container at the force evaluation (lab frame).
struct WallGeometry {
  bool floor = false, left = false, right = false;
  double y_floor = 0;       ///< m
  double v_wall = 0;        ///< vertical velocity of the container (m/s)
  double width = 0;         ///< m; left wall at x = 0, right at x = width
  double top = 0;           ///< lab y of the side walls' top (m)
};

/// Per-particle tangential spring elongation for each wall (empty when no history is kept) and the
/// contact flags used to count onsets (bit w set = touching wall w).
struct WallContacts {
  std::vector<double> xi[3];
  std::vector<std::uint8_t> touching;
};

/// Force and torque accumulators (one set per thread; thread 0 uses the particle arrays' own).
struct ForceBuffer {
  double* fx;
  double* fy;
  double* tq;
};

template <TangentialRole T>
constexpr bool kKeepsHistory = T == TangentialRole::SpringCoulomb || T == TangentialRole::Mindlin;

/// Pair forces of rows [i0, i1) of the half list, accumulated into `out` (for both partners).
/// Returns the number of touching pairs.
template <NormalRole N, TangentialRole T, bool Clamp>
long pair_forces(const ParticleArrays& p, NeighbourList& nl, const PairLaw& pp, double dt, std::size_t i0,
                 std::size_t i1, ForceBuffer out) {
  constexpr bool kHistory = kKeepsHistory<T>;
  constexpr bool kTorque = T != TangentialRole::None;
  double* __restrict fx = out.fx;
  double* __restrict fy = out.fy;
  double* __restrict tq = out.tq;
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict w = p.w.data();
  const double* __restrict r = p.r.data();
  const std::int32_t* start = nl.row_start().data();
  const std::int32_t* partner = nl.partner().data();
  double* xi = kHistory ? nl.history().data() : nullptr;
  long touching = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    const double xi_ = x[i], yi = y[i], ri = r[i], vxi = vx[i], vyi = vy[i], wi = w[i];
    double fxi = 0, fyi = 0, tqi = 0;
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::int32_t j = partner[k];
      const double dx = xi_ - x[j], dy = yi - y[j], rs = ri + r[j];
      const double d2 = dx * dx + dy * dy;
      if (d2 >= rs * rs) {
        if constexpr (kHistory) {
          if (xi[k] != 0) xi[k] = 0;  // separated: the spring is dropped (store only when needed)
        }
        continue;
      }
      ++touching;
      const double dist = std::sqrt(d2), inv = 1.0 / dist;
      const double nx = dx * inv, ny = dy * inv, delta = rs - dist;
      const double dvx = vxi - vx[j], dvy = vyi - vy[j];
      const double vn = dvx * nx + dvy * ny;
      const double fn = normal_force<N, Clamp>(delta, vn, pp);
      double ft = 0;
      if constexpr (kTorque) {
        const double ut = -dvx * ny + dvy * nx - (wi * ri + w[j] * r[j]);
        double unused = 0;
        ft = tangential_force<T>(ut, fn, delta, dt, kHistory ? xi[k] : unused, pp);
      }
      const double cfx = fn * nx - ft * ny, cfy = fn * ny + ft * nx;
      fxi += cfx, fyi += cfy;
      fx[j] -= cfx, fy[j] -= cfy;
      if constexpr (kTorque) {
        tqi -= ri * ft;
        tq[j] -= r[j] * ft;
      }
    }
    fx[i] += fxi, fy[i] += fyi;
    if constexpr (kTorque) tq[i] += tqi;
  }
  return touching;
}

/// Wall forces of particles [i0, i1), added to the particle arrays' forces. The wall's velocity
/// enters the relative velocity (side-wall friction is what drives the convection).
/// Returns the number of particle-wall contacts; `loads` gets this block's share when Record.
template <NormalRole N, TangentialRole T, bool Clamp, bool Record>
long wall_forces(ParticleArrays& p, const PairLaw& pw, const WallGeometry& g, WallContacts& wc, double dt,
                 std::size_t i0, std::size_t i1, WallLoads& loads) {
  constexpr bool kHistory = kKeepsHistory<T>;
  constexpr bool kTorque = T != TangentialRole::None;
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict w = p.w.data();
  const double* __restrict r = p.r.data();
  long touching = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    std::uint8_t now = 0;
    // Cheap reject: most particles touch no wall.
    const bool near_floor = g.floor && y[i] - r[i] < g.y_floor;
    const bool below_top = y[i] <= g.top;
    const bool near_left = g.left && below_top && x[i] < r[i];
    const bool near_right = g.right && below_top && x[i] > g.width - r[i];
    if (near_floor | near_left | near_right) {
      for (int wall = 0; wall < 3; ++wall) {
        double nx, ny, delta;
        if (wall == 0) {
          if (!near_floor) continue;
          nx = 0, ny = 1, delta = r[i] - (y[i] - g.y_floor);
        } else if (wall == 1) {
          if (!near_left) continue;
          nx = 1, ny = 0, delta = r[i] - x[i];
        } else {
          if (!near_right) continue;
          nx = -1, ny = 0, delta = r[i] - (g.width - x[i]);
        }
        now |= static_cast<std::uint8_t>(1u << wall);
        const double dvx = vx[i], dvy = vy[i] - g.v_wall;
        const double vn = dvx * nx + dvy * ny;
        const double fn = normal_force<N, Clamp>(delta, vn, pw);
        double ft = 0;
        if constexpr (kTorque) {
          const double ut = -dvx * ny + dvy * nx - w[i] * r[i];
          double unused = 0;
          ft = tangential_force<T>(ut, fn, delta, dt, kHistory ? wc.xi[wall][i] : unused, pw);
        }
        const double cfx = fn * nx - ft * ny, cfy = fn * ny + ft * nx;
        p.fx[i] += cfx, p.fy[i] += cfy;
        if constexpr (kTorque) p.tq[i] -= r[i] * ft;
        if constexpr (Record) {
          WallLoad& l = loads.wall[wall];
          l.fx += cfx, l.fy += cfy;
          ++l.contacts;
          if (!(wc.touching[i] & (1u << wall))) ++l.onsets;
        }
      }
    }
    if constexpr (kHistory) {
      // Separated from a wall: its spring is dropped.
      for (int wall = 0; wall < 3; ++wall)
        if (!(now & (1u << wall))) wc.xi[wall][i] = 0;
    }
    wc.touching[i] = now;  // always tracked, so onsets are right when recording starts mid-run
    touching += (now & 1) + ((now >> 1) & 1) + (now >> 2);
  }
  return touching;
}

}  // namespace shaker::native
