// A state that blows up between two guard checks must end the run as a numerical failure, never as
// a crash or an allocation of a grid sized from infinities (found by the stability map: stiffness
// x1000 at the Table 1 step, run past the time-step check).

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "backends/backend_table.h"
#include "native_backend/neighbour_list.h"
#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shaker {
namespace {

TEST(NeighbourListGuard, RefusesNonFinitePositionsAndKeepsTheOldList) {
  native::NeighbourList nl(2e-4, false);
  std::vector<double> x = {0.001, 0.002}, y = {0.001, 0.001}, r = {5e-4, 5e-4};
  ASSERT_TRUE(nl.build(x, y, r));
  const long builds = nl.rebuilds();
  x[1] = NAN;
  EXPECT_FALSE(nl.build(x, y, r));
  x[1] = INFINITY;
  EXPECT_FALSE(nl.build(x, y, r));
  EXPECT_EQ(nl.rebuilds(), builds);
  EXPECT_EQ(nl.partner().size(), 1u);
}

TEST(NeighbourListGuard, AHugeButFiniteSpanBuildsABoundedGrid) {
  native::NeighbourList nl(2e-4, false);
  std::vector<double> x = {0.001, 0.002, 1e250}, y = {0.001, 0.001, -1e250}, r = {5e-4, 5e-4, 5e-4};
  ASSERT_TRUE(nl.build(x, y, r));
  EXPECT_EQ(nl.partner().size(), 1u);
  EXPECT_LT(nl.bytes(), 1u << 20);
}

TEST(NativeBlowUp, StiffnessTimesAThousandPastTheCheckStopsWithAGuard) {
  nlohmann::json spec = test::read_json(test::source_dir() / "experiments" / "stability.json")["base"];
  for (const char* pair : {"particle_particle", "particle_wall"}) {
    auto& m = spec["materials"][pair];
    m["k_n"] = m["k_n"].get<double>() * 1000, m["k_t"] = m["k_t"].get<double>() * 1000;
  }
  Scene s = parse_scene(spec);
  s.allow_unstable = true;
  std::optional<NumericalFailure> on_one_thread;
  for (int threads : {1, 2}) {  // on two threads the rebuild runs inside the step's parallel region
    SCOPED_TRACE(threads);
    auto b = find_backend("native", "backend").create(s, threads);
    long k = 0;
    for (; k < 20000 && !b->failure(); ++k) b->step();
    ASSERT_NE(b->failure(), nullptr) << "ran " << k << " steps";
    EXPECT_FALSE(b->failure()->kind.empty());
    const long stopped_at = b->steps_taken();
    b->step();
    EXPECT_EQ(b->steps_taken(), stopped_at) << "a failed backend must not step on";
    // advance() (on two threads one parallel region for all its steps) stops at the same step.
    auto a = find_backend("native", "backend").create(s, threads);
    long calls = 0;
    const long taken = a->advance(20000, [&] { ++calls; });
    ASSERT_NE(a->failure(), nullptr);
    EXPECT_EQ(taken, stopped_at) << "advance returns the steps it took";
    EXPECT_EQ(a->failure()->kind, b->failure()->kind);
    EXPECT_EQ(a->failure()->step, b->failure()->step);
    EXPECT_EQ(a->steps_taken(), stopped_at);
    EXPECT_EQ(calls, stopped_at) << "after_step is called after the failed step too, then no more";
    // The threads' bits are one thread's, and so is the failure record (kind, step, particle, value).
    if (!on_one_thread) on_one_thread = *a->failure();
    EXPECT_EQ(a->failure()->kind, on_one_thread->kind);
    EXPECT_EQ(a->failure()->step, on_one_thread->step);
    EXPECT_EQ(a->failure()->particle, on_one_thread->particle);
    EXPECT_EQ(a->failure()->message, on_one_thread->message);
  }
}

}  // namespace
}  // namespace shaker

namespace shaker {
namespace {

TEST(NativeEscapeGuard, AParticleOutsideTheWallsStopsTheRunNamingTheWallHeight) {
  // One particle above the 5 mm walls moving out over the left one: once beside the container it
  // must not meet the left wall's half-plane from behind.
  nlohmann::json spec = {
      {"particles", {{"list", {{{"x", 0.0006}, {"y", 0.0052}, {"d", 0.001}, {"vx", -1.0}}}}, {"density", 2500}}},
      {"container", {{"width", 0.01}, {"wall_height", 0.005}}},
      {"materials", test::read_json(test::source_dir() / "experiments" / "baseline.json")["materials"]},
      {"time_step", {{"dt", 3.5e-6}}},
      {"backend", "native"}};
  Scene s = parse_scene(spec);
  auto b = find_backend("native", "backend").create(s, 1);
  for (long k = 0; k < 1000 && !b->failure(); ++k) b->step();
  ASSERT_NE(b->failure(), nullptr);
  EXPECT_EQ(b->failure()->kind, "escape");
  EXPECT_NE(b->failure()->message.find("container.wall_height"), std::string::npos) << b->failure()->message;
}

TEST(NativeEscapeGuard, AParticleInsideTheContainerRunsOn) {
  nlohmann::json spec = {
      {"particles", {{"list", {{{"x", 0.005}, {"y", 0.002}, {"d", 0.001}}}}, {"density", 2500}}},
      {"container", {{"width", 0.01}, {"wall_height", 0.005}}},
      {"materials", test::read_json(test::source_dir() / "experiments" / "baseline.json")["materials"]},
      {"time_step", {{"dt", 3.5e-6}}},
      {"backend", "native"}};
  auto b = find_backend("native", "backend").create(parse_scene(spec), 1);
  for (long k = 0; k < 1000 && !b->failure(); ++k) b->step();
  EXPECT_EQ(b->failure(), nullptr);
}

}  // namespace
}  // namespace shaker
