// Google Benchmark: the Box2D backend against the bare Box2D world it steps (box2d_backend/bare_world.h),
// both from the same settled Table 1 bed, shaken. The adapter adds the container's drive, the failure
// checks (every step) and the overlap scan (every 4 steps), and with wall loads on (as the observers
// ask) its contact listener and the impulse recorder. ns per particle-step in the counters.
//
//   build/tests/shaker_box2d_bench --benchmark_min_time=5

#include <benchmark/benchmark.h>

#include "backends/backend_table.h"
#include "box2d_backend/bare_world.h"
#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shaker {
namespace {

/// The Table 1 bed on Box2D, settled (0.3 s in a still container) once for all benchmarks.
const std::pair<Scene, std::vector<ParticleInit>>& settled_bed() {
  static const auto bed = [] {
    nlohmann::json spec = test::read_json(test::source_dir() / "experiments" / "baseline.json");
    spec["backend"] = "box2d";
    spec.erase("time_step");
    Scene s = parse_scene(spec);
    auto b = find_backend("box2d", "/backend").create(s, 1);
    b->advance(std::lround(0.3 / b->dt()));
    ParticleState st;
    b->read_state(st);
    std::vector<ParticleInit> init(st.size());
    for (std::size_t i = 0; i < st.size(); ++i) init[i] = {st.x[i], st.y[i], st.d[i], st.vx[i], st.vy[i], st.omega[i]};
    return std::make_pair(s, init);
  }();
  return bed;
}

void count(benchmark::State& state, std::size_t particles, long steps_per_iteration) {
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      static_cast<double>(particles) * static_cast<double>(steps_per_iteration) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

constexpr long kSteps = 200;  // a tenth of a cycle per iteration

void BareBox2D(benchmark::State& state) {
  const auto& [scene, init] = settled_bed();
  Scene s = scene;
  s.particles.list = init;
  box2d::BareWorld w(s, init);
  w.start_vibration();
  for (auto _ : state)
    for (long k = 0; k < kSteps; ++k) w.step();
  count(state, w.particles(), kSteps);
}
BENCHMARK(BareBox2D)->Unit(benchmark::kMillisecond);

void Box2DAdapter(benchmark::State& state) {
  const auto& [scene, init] = settled_bed();
  Scene s = scene;
  s.particles.list = init;
  auto b = find_backend("box2d", "/backend").create(s, 1);
  b->start_vibration();
  b->record_wall_loads(state.range(0) != 0);
  for (auto _ : state) b->advance(kSteps);
  count(state, init.size(), kSteps);
}
BENCHMARK(Box2DAdapter)->Arg(0)->Arg(1)->ArgName("wall_loads")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace shaker

BENCHMARK_MAIN();
