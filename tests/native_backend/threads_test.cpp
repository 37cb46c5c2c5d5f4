// The OpenMP path of the native step: the same bits as one thread for any thread count and any
// split of the rows (each thread adds every contribution to its particles in one thread's order,
// see native_backend/force_pass.h), reproducible run to run, and advance() equal to step().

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


TEST(NativeThreads, AnyThreadCountAndAnyRowSplitGiveTheBitsOfOneThreadOnADenseBed) {
  // Every particle touches its neighbours from the first step, so a block boundary cuts through
  // loaded pairs whatever the split: the earlier block's rows reach into the later block, and the
  // later block's thread adds their share itself, in one thread's order.
  const Scene s = parse_scene(test::compressed_lattice(11, false));
  auto one = create_native_backend(s, 1);
  advance(*one, 0, 200);
  ParticleState a;
  one->read_state(a);
  EXPECT_GT(one->contact_count(), 100) << "still touching after 200 steps of expansion";
  for (int threads : {2, 3, 5}) {
    SCOPED_TRACE(threads);
    auto many = create_native_backend(s, threads);
    advance(*many, 0, 200);
    ParticleState b;
    many->read_state(b);
    EXPECT_EQ(one->contact_count(), many->contact_count());
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.vx, b.vx);
    EXPECT_EQ(a.omega, b.omega);
    for (int w = 0; w < 3; ++w) EXPECT_EQ(one->wall_loads().wall[w].fy, many->wall_loads().wall[w].fy);
  }
}

TEST(NativeThreads, AShakenBedOnTwoAndThreeThreadsWithScrambledSplitsHasTheBitsOfOneThread) {
  // A new, uneven row split every 64 steps (thread_split "scrambled"; the default follows the
  // threads' measured speed, so it changes with the machine's load), across settling, rebuilds,
  // re-sorts and side-wall contacts: positions, velocities, spins, contact counts and the wall
  // loads after 34 000 steps, bit for bit.
  nlohmann::json j = test::small_shaken_bed(400, 20);
  const Scene plain = parse_scene(j);
  j["native"] = {{"thread_split", "scrambled"}};
  const Scene scrambled = parse_scene(j);
  auto one = create_native_backend(plain, 1);
  advance(*one, 20000, 14270);
  ParticleState a;
  one->read_state(a);
  for (int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    auto many = create_native_backend(scrambled, threads);
    advance(*many, 20000, 14270);
    ParticleState b;
    many->read_state(b);
    EXPECT_GT(many->active()["thread_split"]["resplits"].get<long>(), 400);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.vy, b.vy);
    EXPECT_EQ(a.omega, b.omega);
    EXPECT_EQ(one->contact_count(), many->contact_count());
    for (int w = 0; w < 3; ++w) {
      EXPECT_EQ(one->wall_loads().wall[w].fy, many->wall_loads().wall[w].fy);
      EXPECT_EQ(one->wall_loads().wall[w].onsets, many->wall_loads().wall[w].onsets);
    }
  }
  EXPECT_GT(one->wall_loads().wall[1].contacts + one->wall_loads().wall[2].contacts, 0) << "side walls touched";
}

}  // namespace
}  // namespace shaker
