// The OpenMP path of the native force pass: bitwise reproducible for a given thread count (fixed
// row blocks, partners in later blocks spilled and added in thread order, no atomics), and the same
// physics as one thread up to the order of the additions.

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "native_backend/native_backend.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

Scene shaken_bed() { return parse_scene(test::small_shaken_bed(400, 20)); }

void advance(Backend& b, long settle_steps, long shaken_steps) {
  for (long k = 0; k < settle_steps; ++k) b.step();
  b.start_vibration();
  b.record_wall_loads(true);
  for (long k = 0; k < shaken_steps; ++k) b.step();
}

TEST(NativeThreads, TwoThreadsGiveBitwiseIdenticalRuns) {
  const Scene s = shaken_bed();
  auto a = create_native_backend(s, 2), b = create_native_backend(s, 2);
  ASSERT_EQ(a->active()["threads"], 2) << "built without OpenMP?";
  advance(*a, 20000, 14270);
  advance(*b, 20000, 14270);
  ParticleState sa, sb;
  a->read_state(sa);
  b->read_state(sb);
  EXPECT_EQ(sa.x, sb.x);
  EXPECT_EQ(sa.vy, sb.vy);
  EXPECT_EQ(sa.omega, sb.omega);
  for (int w = 0; w < 3; ++w) EXPECT_EQ(a->wall_loads().wall[w].fy, b->wall_loads().wall[w].fy);
}

/// What an after_step sees of one step: time, contacts and the wall loads.
struct StepRecord {
  double t, floor_fy, left_fy;
  long contacts;
  bool operator==(const StepRecord&) const = default;
};

StepRecord record(const Backend& b) {
  return {b.time(), b.wall_loads().wall[0].fy, b.wall_loads().wall[1].fy, b.contact_count()};
}

TEST(NativeThreads, AdvanceGivesTheBitsOfStepByStepAndTheSameStepsToItsCallback) {
  // advance() on several threads keeps one parallel region over its steps and fuses each step's
  // first half into the force pass before it; step() runs one step per region. Stretches of
  // uneven length (a stretch's last step is not fused), rebuilds, re-sorts and guard steps
  // (every 50 steps, not fused either) inside them.
  nlohmann::json j = test::small_shaken_bed(400, 20);
  j["native"] = {{"guard_interval", 50}, {"sort_interval", 2}};
  const Scene s = parse_scene(j);
  for (int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    auto stepped = create_native_backend(s, threads), advanced = create_native_backend(s, threads);
    for (long k = 0; k < 15000; ++k) stepped->step();
    advanced->advance(15000);
    stepped->start_vibration(), advanced->start_vibration();
    stepped->record_wall_loads(true), advanced->record_wall_loads(true);
    std::vector<StepRecord> by_step, by_advance;
    const long rebuilds = advanced->neighbour_rebuilds();
    const long sorts = advanced->active()["spatial_sort"]["sorts"].get<long>();
    for (long stretch : {1L, 2L, 7L, 50L, 333L, 4000L}) {
      for (long k = 0; k < stretch; ++k) {
        stepped->step();
        by_step.push_back(record(*stepped));
      }
      advanced->advance(stretch, [&] { by_advance.push_back(record(*advanced)); });
      ASSERT_EQ(advanced->steps_taken(), stepped->steps_taken());
      ParticleState a, b;
      stepped->read_state(a);
      advanced->read_state(b);
      ASSERT_EQ(a.x, b.x) << "after a stretch of " << stretch;
      ASSERT_EQ(a.vy, b.vy);
      ASSERT_EQ(a.omega, b.omega);
    }
    EXPECT_EQ(by_step, by_advance);
    EXPECT_GE(advanced->neighbour_rebuilds() - rebuilds, 4) << "the stretches should hold rebuilds";
    EXPECT_GE(advanced->active()["spatial_sort"]["sorts"].get<long>() - sorts, 2) << "and re-sorts";
    EXPECT_GT(by_advance.back().contacts, 0);
  }
}

TEST(NativeThreads, AdvancesCallbackCannotReadTheParticlesAndItsExceptionComesOut) {
  const Scene s = parse_scene(test::small_shaken_bed(100, 10));
  auto b = create_native_backend(s, 2);
  ParticleState st;
  EXPECT_THROW(b->advance(10, [&] { b->read_state(st); }), std::logic_error);
  auto c = create_native_backend(s, 2);
  long calls = 0;
  EXPECT_THROW(c->advance(10, [&] { if (++calls == 3) throw std::runtime_error("observer failed"); }), std::runtime_error);
  EXPECT_EQ(calls, 3) << "no call after the one that threw";
}

Scene compressed_lattice();

TEST(NativeThreads, TwoAndThreeThreadsMatchOneThreadUpToRoundingOnADenseBed) {
  for (int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    const Scene s = compressed_lattice();
    auto one = create_native_backend(s, 1), two = create_native_backend(s, threads);
    advance(*one, 0, 20);
    advance(*two, 0, 20);
    EXPECT_GT(one->contact_count(), 500);
    EXPECT_EQ(one->contact_count(), two->contact_count());
    ParticleState a, b;
    one->read_state(a);
    two->read_state(b);
    double dx = 0, dv = 0, vmax = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      dx = std::max(dx, std::abs(a.x[i] - b.x[i]) + std::abs(a.y[i] - b.y[i]));
      dv = std::max(dv, std::abs(a.vx[i] - b.vx[i]) + std::abs(a.vy[i] - b.vy[i]) + std::abs(a.omega[i] - b.omega[i]) * 5e-4);
      vmax = std::max(vmax, std::abs(a.vx[i]) + std::abs(a.vy[i]));
    }
    EXPECT_GT(vmax, 1e-3) << "the compressed lattice should be expanding";
    EXPECT_LT(dx, 1e-15) << "m; positions are ~1e-2 m";
    EXPECT_LT(dv, 1e-10 * vmax);
    double fy1 = 0, fy2 = 0;
    for (int w = 0; w < 3; ++w) fy1 += one->wall_loads().wall[w].fy, fy2 += two->wall_loads().wall[w].fy;
    EXPECT_NEAR(fy1, fy2, 1e-9 * std::abs(fy1));
    EXPECT_NE(fy1, 0.0);
  }
}

Scene compressed_lattice() {
  // A compressed lattice (pitch 0.995 d_mean, diameters 0.9-1.1 mm): every particle touches its
  // neighbours from the first step. The thread count changes only the order of the additions, so
  // after a few steps the states agree to rounding (a trajectory over many collisions would not:
  // rounding differences grow chaotically).
  return parse_scene(test::compressed_lattice(11, false));
}

}  // namespace
}  // namespace shaker
