#pragma once
// The force pass of one step: particle pairs from the neighbour list, then the three walls.
// Instantiated once per (normal role, tangential role, clamp, wall-load recording) combination;
// the choice is made once per step outside the loops (see NativeBackend::compute_forces).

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

template <NormalRole N, TangentialRole T, bool Clamp, bool Record>
void force_pass(ParticleArrays& p, NeighbourList& nl, const PairLaw& pp, const PairLaw& pw, const WallGeometry& g,
                WallContacts& wc, double dt, double gravity, WallLoads& loads, long& contacts) {
  constexpr bool kHistory = T == TangentialRole::SpringCoulomb || T == TangentialRole::Mindlin;
  constexpr bool kTorque = T != TangentialRole::None;
  const std::size_t n = p.size();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict tq = p.tq.data();
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict w = p.w.data();
  const double* __restrict r = p.r.data();
  for (std::size_t i = 0; i < n; ++i) {
    fx[i] = 0;
    fy[i] = -gravity * p.m[i];
    tq[i] = 0;
  }
  const std::int32_t* start = nl.row_start().data();
  const std::int32_t* partner = nl.partner().data();
  double* xi = kHistory ? nl.history().data() : nullptr;
  long touching = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi_ = x[i], yi = y[i], ri = r[i], vxi = vx[i], vyi = vy[i], wi = w[i];
    double fxi = 0, fyi = 0, tqi = 0;
    for (std::int32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::int32_t j = partner[k];
      const double dx = xi_ - x[j], dy = yi - y[j], rs = ri + r[j];
      const double d2 = dx * dx + dy * dy;
      if (d2 >= rs * rs) {
        if constexpr (kHistory) xi[k] = 0;  // separated: the spring is dropped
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
        double dummy = 0;
        ft = tangential_force<T>(ut, fn, delta, dt, kHistory ? xi[k] : dummy, pp);
      }
      const double cfx = fn * nx - ft * ny, cfy = fn * ny + ft * nx;
      fxi += cfx, fyi += cfy;
      fx[j] -= cfx, fy[j] -= cfy;
      if constexpr (kTorque) {
        tqi -= ri * ft;
        tq[j] -= r[j] * ft;
      }
    }
    fx[i] += fxi, fy[i] += fyi, tq[i] += tqi;
  }

  // Walls: rigid planes moving with the container. The wall's velocity enters the relative
  // velocity (side-wall friction is what drives the convection).
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t now = 0;
    for (int wall = 0; wall < 3; ++wall) {
      double nx, ny, delta;
      if (wall == 0) {
        if (!g.floor) continue;
        nx = 0, ny = 1, delta = r[i] - (y[i] - g.y_floor);
      } else {
        if (wall == 1 ? !g.left : !g.right) continue;
        if (y[i] > g.top) continue;  // above the side walls
        nx = wall == 1 ? 1 : -1, ny = 0;
        delta = wall == 1 ? r[i] - x[i] : r[i] - (g.width - x[i]);
      }
      if (delta <= 0) {
        if constexpr (kHistory) wc.xi[wall][i] = 0;
        continue;
      }
      now |= static_cast<std::uint8_t>(1u << wall);
      const double dvx = vx[i], dvy = vy[i] - g.v_wall;
      const double vn = dvx * nx + dvy * ny;
      const double fn = normal_force<N, Clamp>(delta, vn, pw);
      double ft = 0;
      if constexpr (kTorque) {
        const double ut = -dvx * ny + dvy * nx - w[i] * r[i];
        double dummy = 0;
        ft = tangential_force<T>(ut, fn, delta, dt, kHistory ? wc.xi[wall][i] : dummy, pw);
      }
      const double cfx = fn * nx - ft * ny, cfy = fn * ny + ft * nx;
      fx[i] += cfx, fy[i] += cfy;
      if constexpr (kTorque) tq[i] -= r[i] * ft;
      if constexpr (Record) {
        WallLoad& l = loads.wall[wall];
        l.fx += cfx, l.fy += cfy;
        ++l.contacts;
        if (!(wc.touching[i] & (1u << wall))) ++l.onsets;
      }
    }
    wc.touching[i] = now;  // always tracked, so onsets are right when recording starts mid-run
    touching += __builtin_popcount(now);
  }
  contacts = touching;
}

}  // namespace shaker::native
