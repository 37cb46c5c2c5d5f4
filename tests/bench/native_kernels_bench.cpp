// Google Benchmark of the native backend's kernels on a dense, slightly compressed polydisperse bed
// (a settled bed's contact density: every particle touches about four partners), and of the whole
// step on the baseline scene. Counters are per particle: "ns_per_particle" is the time of one
// kernel call divided by the particle count. Not a test (no assertions); run:
//   ./build/tests/shaker_kernel_bench [--benchmark_filter=PairForces]
// The figures the README quotes come from `shaker bench` (whole shaken cycles); this target times
// the kernels in isolation, to see where a step's time goes.

#include <benchmark/benchmark.h>

#include <cmath>

#include "backend/wall_loads.h"
#include "contact/linear_contact.h"
#include "native_backend/force_pass.h"
#include "native_backend/integrator.h"
#include "native_backend/native_backend.h"
#include "native_backend/neighbour_list.h"
#include "native_backend/particle_arrays.h"
#include "native_backend/wall_candidates.h"
#include "scene/packing.h"
#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shaker::native {
namespace {

constexpr double kD = 1e-3;

/// n particles on a triangular lattice of pitch 0.99 d_mean (about 1 % overlap at mean size),
/// diameters 0.9-1.1 mm, 50 particles per row, small random velocities.
ParticleArrays dense_bed(std::size_t n) {
  ParticleArrays p;
  p.resize(n);
  Rng rng(3);
  const double pitch = 0.99 * kD;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t row = i / 50, col = i % 50;
    p.x[i] = (col + 0.5 + 0.5 * (row % 2)) * pitch;
    p.y[i] = (row * std::sqrt(3.0) / 2 + 0.5) * pitch;
    p.r[i] = 0.5 * rng.uniform(0.9 * kD, 1.1 * kD);
    p.vx[i] = rng.uniform(-0.01, 0.01), p.vy[i] = rng.uniform(-0.01, 0.01);
    const double m = sphere_mass(2500, 2 * p.r[i]);
    p.m[i] = m, p.inv_m[i] = 1 / m, p.inv_I[i] = 1 / (0.1 * m * 4 * p.r[i] * p.r[i]);
  }
  return p;
}

/// Time per call divided by the particle count, shown in ns.
benchmark::Counter per_particle(std::size_t n) {
  return benchmark::Counter(static_cast<double>(n),
                            benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
benchmark::Counter per_particle(int n) { return per_particle(static_cast<std::size_t>(n)); }

/// The dense bed with its neighbour list at the production skin (0.2 d, history kept).
struct ListedBed {
  ParticleArrays p;
  NeighbourList nl{0.2 * kD, true};
  explicit ListedBed(std::size_t n) : p(dense_bed(n)) { nl.build(p.x, p.y, p.r); }
};

PairLaw table1_pp() { return {5289, 8.337e-3, 5289, 1.0, 0}; }

void PairForcesSpringCoulomb(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ListedBed bed(n);
  ParticleArrays& p = bed.p;
  NeighbourList& nl = bed.nl;
  TouchingPairs scratch;
  long touching = 0;
  for (auto _ : state) {
    touching = pair_forces<NormalModel::Linear, DampingModel::ConstantDashpot, TangentialModel::SpringCoulomb, false>(
        p, nl, table1_pp(), 3.5e-6, 0, n, {p.f.data()}, scratch,
        {nl.history().data(), 0, INT32_MAX});
    benchmark::DoNotOptimize(p.f.data());
  }
  state.counters["touching_per_particle"] = static_cast<double>(touching) / static_cast<double>(n);
  state.counters["listed_per_particle"] = static_cast<double>(nl.pair_count()) / static_cast<double>(n);
  state.counters["ns_per_particle"] = per_particle(n);
}
BENCHMARK(PairForcesSpringCoulomb)->Arg(1000)->Arg(16000)->Arg(64000);

void NeighbourListBuild(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ListedBed bed(n);
  ParticleArrays& p = bed.p;
  NeighbourList& nl = bed.nl;
  for (auto _ : state) {
    nl.build(p.x, p.y, p.r);
    benchmark::DoNotOptimize(nl.partner().data());
  }
  state.counters["ns_per_particle"] = per_particle(n);
}
BENCHMARK(NeighbourListBuild)->Arg(1000)->Arg(64000);

void WallForcesOfCandidates(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ListedBed bed(n);
  ParticleArrays& p = bed.p;
  NeighbourList& nl = bed.nl;
  WallGeometry g;
  g.floor = g.left = g.right = true;
  g.y_floor = 0.01 * kD, g.width = 50 * 0.99 * kD + 0.6 * kD, g.top = 1;
  WallContacts wc;
  for (auto& v : wc.xi) v.assign(n, 0.0);
  wc.touching.assign(n, 0);
  WallCandidates cand;
  cand.select(p, nl, g, wc);
  WallLoads totals;
  WallLoadSum loads{totals};
  const PairLaw pw{10580, 1.667e-2, 10580, 1.0, 0};
  for (auto _ : state) {
    auto c = wall_forces<NormalModel::Linear, DampingModel::ConstantDashpot, TangentialModel::SpringCoulomb, false, true>(
        p.view(), pw, pw, g, wc, 3.5e-6, cand.index().data(), 0, cand.index().size(), loads);
    benchmark::DoNotOptimize(c);
  }
  state.counters["candidates_per_particle"] = static_cast<double>(cand.index().size()) / static_cast<double>(n);
  state.counters["ns_per_particle"] = per_particle(n);
}
BENCHMARK(WallForcesOfCandidates)->Arg(1000);

void KickDrift(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ParticleArrays p = dense_bed(n);
  std::vector<double> xr = p.x, yr = p.y;
  for (auto _ : state) {
    bool moved = kick_drift<true, true>(0, n, 1.75e-6, 3.5e-6, p.view(), 9.81, xr.data(), yr.data(), 1e-8, xr.data(), yr.data(), 1e-8);
    benchmark::DoNotOptimize(moved);
  }
  state.counters["ns_per_particle"] = per_particle(n);
}
BENCHMARK(KickDrift)->Arg(1000);

#if defined(__AVX512F__) && defined(__AVX512VL__)
// Eight doubles at random indices of an L1-resident array: one vgatherdpd against load_eight (the
// touch test's partner loads). docs/performance.md quotes these two on Zen 4.
struct RandomIndices {
  std::vector<double> a = std::vector<double>(1024, 1.0);
  std::vector<std::int32_t> idx = std::vector<std::int32_t>(1 << 14);
  RandomIndices() {
    Rng rng(3);
    for (auto& i : idx) i = static_cast<std::int32_t>(rng.uniform(0, 1023.99));
  }
};

void EightDoublesByGather(benchmark::State& state) {
  RandomIndices r;
  for (auto _ : state)
    for (std::size_t k = 0; k + 8 <= r.idx.size(); k += 8) {
      const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(r.idx.data() + k));
      benchmark::DoNotOptimize(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xFF, vi, r.a.data(), 8));
    }
  state.counters["ns_per_eight"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(r.idx.size() / 8),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(EightDoublesByGather);

void EightDoublesOneByOne(benchmark::State& state) {
  RandomIndices r;
  for (auto _ : state)
    for (std::size_t k = 0; k + 8 <= r.idx.size(); k += 8) benchmark::DoNotOptimize(load_eight(r.a.data(), r.idx.data() + k));
  state.counters["ns_per_eight"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(r.idx.size() / 8),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(EightDoublesOneByOne);
#endif

/// The whole step of the backend on the baseline scene (Table 1, 1000 particles), settling from the
/// lattice: contacts are those of a bed coming to rest, not of the shaken bed `shaker bench` times.
void BaselineStep(benchmark::State& state) {
  Scene s = parse_scene(test::read_json(test::source_dir() / "experiments" / "baseline.json"));
  auto b = create_native_backend(s, static_cast<int>(state.range(0)));
  for (int k = 0; k < 20000; ++k) b->step();
  for (auto _ : state) b->step();
  state.counters["ns_per_particle"] = per_particle(s.particles.count);
}
BENCHMARK(BaselineStep)->Arg(1);

}  // namespace
}  // namespace shaker::native

BENCHMARK_MAIN();
