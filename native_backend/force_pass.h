#pragma once
// The force pass of one step, in two parts that each thread runs on its own block of rows:
// particle pairs from the neighbour list (written to that thread's force buffer), then the walls
// (per particle, no write conflicts). Instantiated once per (normal role, tangential role, clamp,
// wall-load recording) combination; the choice is made once per step outside the loops
// (see NativeBackend::compute_forces).

#include <cstdint>
#include <vector>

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

/// Scratch of one thread's pair pass: the list entries of its rows that touch this step.
struct TouchingPairs {
  std::vector<std::int32_t> entry;
};

/// Pair forces of rows [i0, i1) of the half list, accumulated into `out` (for both partners).
/// Returns the number of touching pairs.
///
/// Two passes: a branch-free overlap test of every listed entry, one flat loop over the entries
/// of the block, which compacts the touching ones; then the forces of those only. A shaken bed
/// touches a sixth of its listed pairs and which ones changes from step to step, so a branch per
/// entry, or an inner loop per row (2-3 entries, varying), is mispredicted at almost every row.
template <NormalRole N, TangentialRole T, bool Clamp>
long pair_forces(const ParticleArrays& p, NeighbourList& nl, const PairLaw& pp, double dt, std::size_t i0,
                 std::size_t i1, ForceBuffer out, TouchingPairs& touching_pairs) {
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
  const std::int32_t* __restrict owner = nl.owner().data();
  const std::int32_t* __restrict partner = nl.partner().data();
  double* __restrict xi = kHistory ? nl.history().data() : nullptr;

  const std::int32_t k0 = nl.row_start()[i0], k1 = nl.row_start()[i1];
  const std::size_t listed = static_cast<std::size_t>(k1 - k0);
  if (touching_pairs.entry.size() < listed) touching_pairs.entry.resize(listed);
  std::int32_t* __restrict hit = touching_pairs.entry.data();
  std::size_t hits = 0;
  for (std::int32_t k = k0; k < k1; ++k) {
    const std::int32_t i = owner[k], j = partner[k];
    const double dx = x[i] - x[j], dy = y[i] - y[j], rs = r[i] + r[j];
    const bool touch = dx * dx + dy * dy < rs * rs;
    hit[hits] = k;
    hits += touch;
    // Separated: the spring is dropped. A multiply by 1 or 0, not a branch (x 1 is exact).
    if constexpr (kHistory) xi[k] *= static_cast<double>(touch);
  }

  // A row's own forces are summed apart and added once, after its last touching pair, as in a
  // loop over rows: the same additions in the same order, so the two-pass split changes no bit.
  double fxi = 0, fyi = 0, tqi = 0;
  for (std::size_t h = 0; h < hits; ++h) {
    const std::int32_t k = hit[h], i = owner[k], j = partner[k];
    const double dx = x[i] - x[j], dy = y[i] - y[j], rs = r[i] + r[j];
    const double dist = std::sqrt(dx * dx + dy * dy), inv = 1.0 / dist;
    const double nx = dx * inv, ny = dy * inv, delta = rs - dist;
    const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
    const double vn = dvx * nx + dvy * ny;
    const double fn = normal_force<N, Clamp>(delta, vn, pp);
    double ft = 0;
    if constexpr (kTorque) {
      const double ut = -dvx * ny + dvy * nx - (w[i] * r[i] + w[j] * r[j]);
      double unused = 0;
      ft = tangential_force<T>(ut, fn, delta, dt, kHistory ? xi[k] : unused, pp);
    }
    const double cfx = fn * nx - ft * ny, cfy = fn * ny + ft * nx;
    fxi += cfx, fyi += cfy;
    fx[j] -= cfx, fy[j] -= cfy;
    if constexpr (kTorque) {
      tqi -= r[i] * ft;
      tq[j] -= r[j] * ft;
    }
    const bool last = h + 1 == hits || owner[hit[h + 1]] != i;
    fx[i] += last ? fxi : 0.0, fy[i] += last ? fyi : 0.0;  // + 0.0 is exact
    fxi = last ? 0.0 : fxi, fyi = last ? 0.0 : fyi;
    if constexpr (kTorque) {
      tq[i] += last ? tqi : 0.0;
      tqi = last ? 0.0 : tqi;
    }
  }
  return static_cast<long>(hits);
}

/// Wall forces of the wall candidates idx[c0, c1) (see WallCandidates), added to the particle
/// arrays' forces. The wall's velocity enters the relative velocity (side-wall friction is what
/// drives the convection). Returns the number of particle-wall contacts; `loads` gets this
/// block's share when Record.
template <NormalRole N, TangentialRole T, bool Clamp, bool Record>
long wall_forces(ParticleArrays& p, const PairLaw& pw, const WallGeometry& g, WallContacts& wc, double dt,
                 const std::int32_t* idx, std::size_t c0, std::size_t c1, WallLoads& loads) {
  constexpr bool kHistory = kKeepsHistory<T>;
  constexpr bool kTorque = T != TangentialRole::None;
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict w = p.w.data();
  const double* __restrict r = p.r.data();
  long touching = 0;
  for (std::size_t c = c0; c < c1; ++c) {
    const std::size_t i = static_cast<std::size_t>(idx[c]);
    std::uint8_t now = 0;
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
