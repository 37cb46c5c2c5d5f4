#pragma once
// The force pass of one step, in two parts that each thread runs on its own block of rows:
// particle pairs from the neighbour list, then the walls of the block's particles. A thread writes
// the forces of its own particles only, and adds every contribution to one of them in the order
// one thread would: first the pairs of earlier blocks' rows that reach into its block (computed
// again, see earlier_rows_forces), then its own rows. So the forces, and everything after them,
// have the same bits for any thread count and any split of the rows: no atomics, no per-thread
// force buffers, nothing summed across threads. Instantiated once per (normal, damping,
// tangential sub-model, clamp, wall-load recording) combination; the choice is made once per step
// outside the loops (with_kernels, src/contact/kernel_dispatch.h).

#include <climits>
#include <cstdint>

#if defined(__AVX__)
#include <immintrin.h>
#endif
#include <vector>

#include "contact/normal_force.h"
#include "contact/tangential_kernels.h"
#include "native_backend/neighbour_list.h"
#include "native_backend/particle_arrays.h"
#include "native_backend/walls.h"

namespace shaker::native {

/// Force and torque accumulators: the particle arrays' own.
struct ForceBuffer {
  ForceTorque* f;
};

/// Where a block's pair pass keeps the spring elongations of its entries (the list's own array,
/// or a copy of a segment of it: entry `xi_base` at xi[0]), and the first particle whose force it
/// must not write (a later block's: its own thread adds that share, see earlier_rows_forces).
struct PairTarget {
  double* xi;
  std::int32_t xi_base;
  std::int32_t own_end;
};

/// Scratch of one thread's pair pass: the list entries of its rows that touch this step, and the
/// force, torques and new spring elongation of each.
struct TouchingPairs {
  std::vector<std::int32_t> entry, i, j;
  std::vector<double> dx, dy;
  std::vector<double> fx, fy, tq_i, tq_j, xi;
  std::vector<std::int32_t> row;     ///< the rows with a touching pair, in order
  std::vector<ForceTorque> row_sum;  ///< each one's sum of its own pairs' contributions
  void reserve(std::size_t n) {
    if (entry.size() >= n) return;
    for (auto* v : {&entry, &i, &j, &row}) v->resize(n);
    for (auto* v : {&dx, &dy, &fx, &fy, &tq_i, &tq_j, &xi}) v->resize(n);
    row_sum.resize(n);
  }
};

#if defined(__AVX512F__) && defined(__AVX512VL__)
/// The eight doubles base[idx[0]], ..., base[idx[7]], loaded one at a time and put together in a
/// register: on Zen 4 this takes about half the time of one vgatherdpd (2.0 against 4.2 ns for
/// eight doubles from an L1-resident array: shaker_kernel_bench, EightDoubles*).
inline __m512d load_eight(const double* __restrict base, const std::int32_t* __restrict idx) {
  const __m128d a = _mm_loadh_pd(_mm_load_sd(base + idx[0]), base + idx[1]);
  const __m128d b = _mm_loadh_pd(_mm_load_sd(base + idx[2]), base + idx[3]);
  const __m128d c = _mm_loadh_pd(_mm_load_sd(base + idx[4]), base + idx[5]);
  const __m128d d = _mm_loadh_pd(_mm_load_sd(base + idx[6]), base + idx[7]);
  const __m256d lo = _mm256_insertf128_pd(_mm256_zextpd128_pd256(a), b, 1);
  const __m256d hi = _mm256_insertf128_pd(_mm256_zextpd128_pd256(c), d, 1);
  return _mm512_maskz_insertf64x4(0xFF, _mm512_castpd256_pd512(lo), hi, 1);  // the cast's upper half is overwritten
}
#endif

/// Pass (1) of pair_forces: the entries [k0, k1) whose pair overlaps (distance^2 < rs2, the
/// list's (r_i + r_j)^2), compacted into hit (entry - k0), hit_i, hit_j, with their separation
/// (hit_dx, hit_dy: pass (2) reads it instead of the positions); a separated pair's spring is
/// dropped (xi *= 0 or 1, exact: not a branch). xi holds the entries from k0 on. Returns the
/// number of touching entries. With AVX-512, eight entries per instruction (load_eight, a mask
/// compare, compress stores); the same comparisons and products as the scalar loop, so the two
/// give the same bits.
template <bool kHistory>
std::size_t touching_entries(const double* __restrict x, const double* __restrict y, const double* __restrict rs2,
                             const std::int32_t* __restrict owner, const std::int32_t* __restrict partner,
                             double* __restrict xi, std::int32_t k0, std::int32_t k1, std::int32_t* __restrict hit,
                             std::int32_t* __restrict hit_i, std::int32_t* __restrict hit_j,
                             double* __restrict hit_dx, double* __restrict hit_dy) {
  std::size_t hits = 0;
  std::int32_t k = k0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m512d one = _mm512_set1_pd(1.0);
  for (; k + 8 <= k1; k += 8) {
    const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(owner + k));
    const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(partner + k));
    // The owners of a list's consecutive entries are consecutive rows (2-3 entries a row): when
    // eight entries span fewer than eight rows, one masked load and an in-register permute
    // replace the owner-side loads (same values, so the same bits).
    __m512d xi_, yi_;
    const std::int32_t base = owner[k], span = owner[k + 7] - base;
    if (span < 8) {
      const __mmask8 rows = static_cast<__mmask8>((2u << span) - 1);
      const __m512i lanes = _mm512_maskz_cvtepi32_epi64(0xFF, _mm256_sub_epi32(vi, _mm256_set1_epi32(base)));
      xi_ = _mm512_maskz_permutexvar_pd(0xFF, lanes, _mm512_maskz_loadu_pd(rows, x + base));
      yi_ = _mm512_maskz_permutexvar_pd(0xFF, lanes, _mm512_maskz_loadu_pd(rows, y + base));
    } else {
      xi_ = load_eight(x, owner + k), yi_ = load_eight(y, owner + k);
    }
    const __m512d dx = _mm512_sub_pd(xi_, load_eight(x, partner + k));
    const __m512d dy = _mm512_sub_pd(yi_, load_eight(y, partner + k));
    const __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
    const __mmask8 touch = _mm512_cmp_pd_mask(d2, _mm512_loadu_pd(rs2 + k), _CMP_LT_OQ);
    // Compress in a register and store all eight lanes (the scratch has 8 spare slots; lanes past
    // the touching ones are overwritten next): a compress straight to memory is much slower on Zen 4.
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(hit + hits),
                        _mm256_maskz_compress_epi32(touch, _mm256_add_epi32(_mm256_set1_epi32(k - k0), lane)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(hit_i + hits), _mm256_maskz_compress_epi32(touch, vi));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(hit_j + hits), _mm256_maskz_compress_epi32(touch, vj));
    _mm512_storeu_pd(hit_dx + hits, _mm512_maskz_compress_pd(touch, dx));
    _mm512_storeu_pd(hit_dy + hits, _mm512_maskz_compress_pd(touch, dy));
    hits += static_cast<std::size_t>(__builtin_popcount(touch));
    if constexpr (kHistory)
      _mm512_storeu_pd(xi + (k - k0), _mm512_mul_pd(_mm512_loadu_pd(xi + (k - k0)), _mm512_maskz_mov_pd(touch, one)));
  }
#endif
  for (; k < k1; ++k) {
    const std::int32_t i = owner[k], j = partner[k];
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    const bool touch = dx * dx + dy * dy < rs2[k];
    hit[hits] = k - k0, hit_i[hits] = i, hit_j[hits] = j, hit_dx[hits] = dx, hit_dy[hits] = dy;
    hits += touch;
    if constexpr (kHistory) xi[k - k0] *= static_cast<double>(touch);
  }
  return hits;
}

/// Pass (2) of pair_forces: the force of each of the `hits` touching pairs, independent of the
/// others: no store that a later pair reads, so the compiler vectorises it (indexed loads; sqrt
/// and division are correctly rounded in a vector lane as in a scalar). xi[hit[h]] is a pair's spring
/// before the step; its new elongation goes to tp.xi.
template <NormalModel N, DampingModel D, TangentialModel T, bool Clamp>
inline void touching_pair_forces(ConstParticleView p, const PairLaw& pp, double dt, const double* __restrict xi,
                                 TouchingPairs& tp, std::size_t hits) {
  constexpr bool kHistory = kTangentialHistory<T>;
  constexpr bool kTorque = kTangentialForce<T>;
  const std::int32_t* __restrict hit = tp.entry.data();
  const std::int32_t* __restrict hit_i = tp.i.data();
  const std::int32_t* __restrict hit_j = tp.j.data();
  double* __restrict cfx = tp.fx.data();
  double* __restrict cfy = tp.fy.data();
  double* __restrict ti = tp.tq_i.data();
  double* __restrict tj = tp.tq_j.data();
  double* __restrict xin = tp.xi.data();
  const double* __restrict hit_dx = tp.dx.data();
  const double* __restrict hit_dy = tp.dy.data();
#pragma omp simd
  for (std::size_t h = 0; h < hits; ++h) {
    const std::int32_t k = hit[h], i = hit_i[h], j = hit_j[h];
    const double dx = hit_dx[h], dy = hit_dy[h], rs = p.r[i] + p.r[j];
    const double dist = std::sqrt(dx * dx + dy * dy), inv = 1.0 / dist;
    const double nx = dx * inv, ny = dy * inv, delta = rs - dist;
    const double dvx = p.vx[i] - p.vx[j], dvy = p.vy[i] - p.vy[j];
    const double vn = dvx * nx + dvy * ny;
    const double fn = normal_force<N, D, Clamp>(delta, -vn, pp);
    double ft = 0;
    if constexpr (kTorque) {
      const double ut = -dvx * ny + dvy * nx - (p.w[i] * p.r[i] + p.w[j] * p.r[j]);
      double spring = kHistory ? xi[k] : 0.0;
      ft = TangentialKernel<T>::force(ut, fn, delta, dt, spring, pp);
      if constexpr (kHistory) xin[h] = spring;
      ti[h] = p.r[i] * ft, tj[h] = p.r[j] * ft;
    }
    cfx[h] = fn * nx - ft * ny, cfy[h] = fn * ny + ft * nx;
  }
}

#if defined(__AVX__)
/// Pass (3) of pair_forces on one thread (every partner is the block's own), without a branch per
/// row: a row's end is where the next touching pair has another owner, and which pair that is
/// changes from step to step, so a branch there is mispredicted at about every other row. First
/// each pair's share is subtracted from its partner, in pair order, while each row's own sum is
/// carried in a register (reset by a mask at a row's first pair) and stored to that row's slot;
/// then each row's sum is added to its owner. The same bits as accumulate_pairs: a partner j is
/// always later than its owner i (a half list), so by the time row i ends every subtraction from
/// i's record has been made (they come from earlier rows) and none comes after; adding the sums
/// last adds each to the same value, and a sum's additions are the same, in the same order.
template <bool kHistory, bool kTorque>
inline void accumulate_pairs_unbounded(TouchingPairs& tp, std::size_t hits, double* __restrict xi,
                                       ForceTorque* __restrict f) {
  if constexpr (kHistory) {  // the new springs, in a loop of their own: fewer live pointers below
    const std::int32_t* __restrict hit = tp.entry.data();
    const double* __restrict xin = tp.xi.data();
    for (std::size_t h = 0; h < hits; ++h) xi[hit[h]] = xin[h];
  }
  const std::int32_t* __restrict hit_i = tp.i.data();
  const std::int32_t* __restrict hit_j = tp.j.data();
  const double* __restrict cfx = tp.fx.data();
  const double* __restrict cfy = tp.fy.data();
  const double* __restrict ti = tp.tq_i.data();
  const double* __restrict tj = tp.tq_j.data();
  std::int32_t* __restrict row = tp.row.data();
  auto* __restrict row_sum = reinterpret_cast<double*>(tp.row_sum.data());
  auto* __restrict out = reinterpret_cast<double*>(f);
  __m256d sum = _mm256_setzero_pd();  // the row's (fx, fy, tq, -)
  std::int32_t owner = -1;
  std::size_t rows = 0;  // slots used, the current row's included
  for (std::size_t h = 0; h < hits; ++h) {
    const std::int32_t i = hit_i[h], j = hit_j[h];
    const bool same_row = i == owner;
    // All ones keeps the sum, all zeros resets it to +0 (what setzero gives): an AND, exact.
    const __m256d keep = _mm256_castsi256_pd(_mm256_set1_epi64x(-static_cast<long long>(same_row)));
    const __m128d force = _mm_loadh_pd(_mm_load_sd(cfx + h), cfy + h);  // (fx, fy), for both partners
    const __m256d on_i = _mm256_insertf128_pd(_mm256_castpd128_pd256(force), _mm_set_sd(kTorque ? -ti[h] : 0.0), 1);
    const __m256d on_j = _mm256_insertf128_pd(_mm256_castpd128_pd256(force), _mm_set_sd(kTorque ? tj[h] : 0.0), 1);
    sum = _mm256_add_pd(_mm256_and_pd(sum, keep), on_i);
    rows += !same_row;
    owner = i;
    row[rows - 1] = i;
    _mm256_store_pd(row_sum + 4 * (rows - 1), sum);
    double* fj = out + 4 * static_cast<std::size_t>(j);
    _mm256_store_pd(fj, _mm256_sub_pd(_mm256_load_pd(fj), on_j));
  }
  for (std::size_t s = 0; s < rows; ++s) {
    double* fi = out + 4 * static_cast<std::size_t>(row[s]);
    _mm256_store_pd(fi, _mm256_add_pd(_mm256_load_pd(fi), _mm256_load_pd(row_sum + 4 * s)));
  }
}
#endif

/// Pass (3) of pair_forces: the forces of the `hits` touching pairs added in row order, the new
/// spring elongations stored (xi[hit[h]]). A row's own forces are summed apart and added once,
/// after its last touching pair (hit_i[hits] is the sentinel -1). With kBounded, a partner
/// j >= own_end (a later block's particle) is not written; without, that branch is not compiled
/// (the one-thread pass keeps its pointers in registers). A pair's force and torque go to a
/// particle's record in one 4-wide vector operation: the same additions, lane by lane, as three
/// scalar ones (a row's torque sum tq_i - t is tq_i + (-t), exactly).
template <bool kHistory, bool kTorque, bool kBounded>
inline void accumulate_pairs(const TouchingPairs& tp, std::size_t hits, std::int32_t own_end, double* __restrict xi,
                             ForceTorque* __restrict f) {
  const std::int32_t* __restrict hit = tp.entry.data();
  const std::int32_t* __restrict hit_i = tp.i.data();
  const std::int32_t* __restrict hit_j = tp.j.data();
  const double* __restrict cfx = tp.fx.data();
  const double* __restrict cfy = tp.fy.data();
  const double* __restrict ti = tp.tq_i.data();
  const double* __restrict tj = tp.tq_j.data();
  const double* __restrict xin = tp.xi.data();
#if defined(__AVX__)
  auto* out = reinterpret_cast<double*>(f);
  __m256d sum = _mm256_setzero_pd();  // the row's (fx, fy, tq, -)
  for (std::size_t h = 0; h < hits; ++h) {
    const std::int32_t i = hit_i[h], j = hit_j[h];
    if constexpr (kHistory) xi[hit[h]] = xin[h];
    sum = _mm256_add_pd(sum, _mm256_set_pd(0.0, kTorque ? -ti[h] : 0.0, cfy[h], cfx[h]));
    if (!kBounded || j < own_end) {
      double* fj = out + 4 * static_cast<std::size_t>(j);
      _mm256_store_pd(fj, _mm256_sub_pd(_mm256_load_pd(fj), _mm256_set_pd(0.0, kTorque ? tj[h] : 0.0, cfy[h], cfx[h])));
    }
    if (hit_i[h + 1] != i) {  // the row's last touching pair
      double* fi = out + 4 * static_cast<std::size_t>(i);
      _mm256_store_pd(fi, _mm256_add_pd(_mm256_load_pd(fi), sum));
      sum = _mm256_setzero_pd();
    }
  }
#else
  double fxi = 0, fyi = 0, tqi = 0;
  for (std::size_t h = 0; h < hits; ++h) {
    const std::int32_t i = hit_i[h], j = hit_j[h];
    if constexpr (kHistory) xi[hit[h]] = xin[h];
    fxi += cfx[h], fyi += cfy[h];
    if constexpr (kTorque) tqi -= ti[h];
    if (!kBounded || j < own_end) {
      f[j].x -= cfx[h], f[j].y -= cfy[h];
      if constexpr (kTorque) f[j].t -= tj[h];
    }
    if (hit_i[h + 1] != i) {  // the row's last touching pair
      f[i].x += fxi, f[i].y += fyi;
      if constexpr (kTorque) f[i].t += tqi;
      fxi = 0, fyi = 0, tqi = 0;
    }
  }
#endif
}

/// Pair forces of rows [i0, i1) of the half list, accumulated into `out` (for both partners,
/// up to target.own_end). Returns the number of touching pairs.
///
/// Three passes. (1) A branch-free overlap test of every listed entry, one flat loop over the
/// entries of the block, which compacts the touching ones: a shaken bed touches a sixth of its
/// listed pairs and which ones changes from step to step, so a branch per entry, or an inner loop
/// per row (2-3 entries, varying), is mispredicted at almost every row. (2) The force of each
/// touching pair, independent of the others (vectorised). (3) The accumulation, in the order of a
/// loop over rows: the same additions in the same order as one fused loop, so the split changes
/// no bit.
template <NormalModel N, DampingModel D, TangentialModel T, bool Clamp, bool kBounded = false, class PairList>
long pair_forces(const ParticleArrays& p, const PairList& nl, const PairLaw& pp, double dt, std::size_t i0,
                 std::size_t i1, ForceBuffer out, TouchingPairs& touching_pairs, PairTarget target) {
  constexpr bool kHistory = kTangentialHistory<T>;
  constexpr bool kTorque = kTangentialForce<T>;
  const std::int32_t k0 = nl.row_start()[i0], k1 = nl.row_start()[i1];
  double* __restrict xi = kHistory ? target.xi + (k0 - target.xi_base) : nullptr;  // entry k0 at xi[0]
  touching_pairs.reserve(static_cast<std::size_t>(k1 - k0) + 8);  // the row sentinel; 8 lanes of a vector store
  const std::size_t hits =
      touching_entries<kHistory>(p.x.data(), p.y.data(), nl.touch_distance2().data(), nl.owner().data(),
                                 nl.partner().data(), xi, k0, k1, touching_pairs.entry.data(), touching_pairs.i.data(),
                                 touching_pairs.j.data(), touching_pairs.dx.data(), touching_pairs.dy.data());
  touching_pairs.i[hits] = -1;  // no row: the last touching pair ends its row
  touching_pair_forces<N, D, T, Clamp>(p.view(), pp, dt, xi, touching_pairs, hits);
#if defined(__AVX__)
  if constexpr (!kBounded)
    accumulate_pairs_unbounded<kHistory, kTorque>(touching_pairs, hits, xi, out.f);
  else
#endif
    accumulate_pairs<kHistory, kTorque, kBounded>(touching_pairs, hits, target.own_end, xi, out.f);
  return static_cast<long>(hits);
}

/// The share of the particles [r0, r1) in the pairs of the earlier rows [l0, r0) (other blocks')
/// that reach into them: the same touch test and pair force as those rows' own pass (the same
/// bits), subtracted from the partners in row order. Run before the block's own rows, this gives
/// each particle its contributions in the order one thread adds them. Reads only the rows with a
/// partner in [r0, r1) and those partners, and writes no spring (the rows' own thread does).
template <NormalModel N, DampingModel D, TangentialModel T, bool Clamp>
void earlier_rows_forces(const ParticleArrays& p, const NeighbourList& nl, const PairLaw& pp, double dt, std::size_t l0,
                         std::size_t r0, std::size_t r1, ForceBuffer out, TouchingPairs& tp) {
  constexpr bool kHistory = kTangentialHistory<T>;
  constexpr bool kTorque = kTangentialForce<T>;
  const std::int32_t* start = nl.row_start().data();
  const std::int32_t* partner = nl.partner().data();
  const double* x = p.x.data();
  const double* y = p.y.data();
  const double* rs2 = nl.touch_distance2().data();
  const auto lo = static_cast<std::int32_t>(r0), hi = static_cast<std::int32_t>(r1);
  tp.reserve(static_cast<std::size_t>(start[r0] - start[l0]) + 8);
  std::size_t hits = 0;
  for (std::size_t i = l0; i < r0; ++i) {
    std::int32_t k = start[i + 1];
    while (k > start[i] && partner[k - 1] >= lo) --k;  // partners are sorted: the row's tail
    for (; k < start[i + 1] && partner[k] < hi; ++k) {
      const std::int32_t j = partner[k];
      const double dx = x[i] - x[j], dy = y[i] - y[j];
      if (dx * dx + dy * dy < rs2[k]) {
        tp.entry[hits] = k, tp.i[hits] = static_cast<std::int32_t>(i), tp.j[hits] = j;
        tp.dx[hits] = dx, tp.dy[hits] = dy;
        ++hits;
      }
    }
  }
  // The springs before the step, read from the list (absolute entries): their rows' thread writes
  // its new ones elsewhere until the force pass ends (see NativeBackend::force_block).
  const double* xi = kHistory ? nl.history().data() : nullptr;
  touching_pair_forces<N, D, T, Clamp>(p.view(), pp, dt, xi, tp, hits);
  for (std::size_t h = 0; h < hits; ++h) {
    const auto j = static_cast<std::size_t>(tp.j[h]);
    out.f[j].x -= tp.fx[h], out.f[j].y -= tp.fy[h];
    if constexpr (kTorque) out.f[j].t -= tp.tq_j[h];
  }
}

/// Wall forces of the wall candidates idx[c0, c1) (see WallCandidates), added to the particle
/// arrays' forces. The wall's velocity enters the relative velocity (side-wall friction is what
/// drives the convection); for a leaning wall its vertical motion splits into the wall's normal
/// and tangential motion through the contact frame (n, t) itself. The side walls have their own law
/// (the floor's, or with mu = 0 outside the phase windows of materials.side_friction_phase). Returns the number of particle-wall contacts; `loads` (a WallLoadSum
/// or WallLoadLog) gets each contact in candidate order when Record.
template <NormalModel N, DampingModel D, TangentialModel T, bool Clamp, bool Record, class Loads>
long wall_forces(ParticleView p, const PairLaw& floor_law, const PairLaw& side_law, const WallGeometry& g, WallContacts& wc, double dt,
                 const std::int32_t* idx, std::size_t c0, std::size_t c1, Loads& loads) {
  constexpr bool kHistory = kTangentialHistory<T>;
  constexpr bool kTorque = kTangentialForce<T>;
  long touching = 0;
  for (std::size_t c = c0; c < c1; ++c) {
    const std::size_t i = static_cast<std::size_t>(idx[c]);
    std::uint8_t now = 0;
    const bool near_floor = g.floor && p.y[i] - p.r[i] < g.y_floor;
    const bool below_top = p.y[i] <= g.top;
    const double s_left = g.left_distance(p.x[i], p.y[i]), s_right = g.right_distance(p.x[i], p.y[i]);
    const bool near_left = g.left && below_top && s_left < p.r[i];
    const bool near_right = g.right && below_top && s_right < p.r[i];
    // One contact with wall W (inward normal (nx, ny), overlap delta): W a constant, so the wall's
    // load sums are named, not indexed, and the compiler keeps them in registers.
    const auto contact = [&]<int W>(double nx, double ny, double delta) {
      now |= static_cast<std::uint8_t>(1u << W);
      const PairLaw& pw = W == 0 ? floor_law : side_law;
      const double dvx = p.vx[i], dvy = p.vy[i] - g.v_wall;
      const double vn = dvx * nx + dvy * ny;
      const double fn = normal_force<N, D, Clamp>(delta, -vn, pw);
      double ft = 0;
      if constexpr (kTorque) {
        const double ut = -dvx * ny + dvy * nx - p.w[i] * p.r[i];
        double unused = 0;
        ft = TangentialKernel<T>::force(ut, fn, delta, dt, kHistory ? wc.xi[W][i] : unused, pw);
      }
      const double cfx = fn * nx - ft * ny, cfy = fn * ny + ft * nx;
      p.f[i].x += cfx, p.f[i].y += cfy;
      if constexpr (kTorque) p.f[i].t -= p.r[i] * ft;
      if (!wc.ft[W].empty()) wc.ft[W][i] = ft;  // for frames only
      if constexpr (Record) loads.template add<W>(cfx, cfy, !(wc.touching[i] & (1u << W)));
    };
    if (near_floor) contact.template operator()<0>(0, 1, p.r[i] - (p.y[i] - g.y_floor));
    if (near_left) contact.template operator()<1>(g.cos_l, g.sin_l, p.r[i] - s_left);
    if (near_right) contact.template operator()<2>(-g.cos_r, g.sin_r, p.r[i] - s_right);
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
