// A small shaken bed: the neighbour list never misses a contact, the floor carries the weight,
// the container follows its trajectory exactly, friction-free scenes keep no history, and runs
// are bitwise reproducible.

#include <cmath>
#include <set>

#include <gtest/gtest.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "native_backend/native_backend.h"
#include "native_backend/neighbour_list.h"
#include "scene/container_motion.h"
#include "scene/packing.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

nlohmann::json small_bed(int count = 200, double width_over_d = 20) {
  return {{"particles", {{"count", count}, {"diameter", {{"min", 0.9e-3}, {"max", 1.1e-3}}}, {"density", 2500}}},
          {"container", {{"width_over_d", width_over_d}, {"wall_height_over_d", 100}}},
          {"vibration", {{"frequency", 20}, {"amplitude_over_d", 1.0}}},
          {"materials", test::table1_materials()},
          {"time_step", {{"dt", 3.504e-6}}},
          {"run", {{"warmup_cycles", 1}, {"measure_cycles", 1}}}};
}

void settle(Backend& b, double seconds) {
  for (long k = 0; k < std::lround(seconds / b.dt()); ++k) b.step();
}

TEST(NativeNeighbourList, ListMatchesBruteForceOnRandomSets) {
  Rng rng(3);
  std::vector<double> x(500), y(500), r(500);
  for (int i = 0; i < 500; ++i) x[i] = rng.uniform(0, 0.03), y[i] = rng.uniform(0, 0.02), r[i] = rng.uniform(4.5e-4, 5.5e-4);
  const double skin = 2e-4;
  native::NeighbourList nl(skin, true);
  ASSERT_TRUE(nl.build(x, y, r));
  std::set<std::pair<int, int>> listed;
  for (int i = 0; i < 500; ++i)
    for (int k = nl.row_start()[i]; k < nl.row_start()[i + 1]; ++k) listed.insert({i, nl.partner()[k]});
  std::size_t expected = 0;
  for (int i = 0; i < 500; ++i)
    for (int j = i + 1; j < 500; ++j) {
      double dx = x[i] - x[j], dy = y[i] - y[j], cut = r[i] + r[j] + skin;
      if (dx * dx + dy * dy < cut * cut) {
        ++expected;
        EXPECT_TRUE(listed.count({i, j})) << i << "," << j;
      }
    }
  EXPECT_EQ(listed.size(), expected);
}

TEST(NativeNeighbourList, ABuildSharedAmongThreadsGivesTheOneThreadListAndHistory) {
  Rng rng(5);
  const int n = 3000;
  std::vector<double> x(n), y(n), r(n);
  for (int i = 0; i < n; ++i) x[i] = rng.uniform(0, 0.06), y[i] = rng.uniform(0, 0.03), r[i] = rng.uniform(4.5e-4, 5.5e-4);
  native::NeighbourList one(2e-4, true);
  ASSERT_TRUE(one.build(x, y, r));
  for (std::size_t k = 0; k < one.history().size(); ++k) one.history()[k] = static_cast<double>(k) + 0.5;  // springs to carry
  for (int threads : {2, 3}) {
    SCOPED_TRACE(threads);
    native::NeighbourList shared = one, serial = one;
    std::vector<double> xm = x;
    for (int i = 0; i < n; i += 7) xm[static_cast<std::size_t>(i)] += 1.5e-4;  // some pairs leave, some join
    bool ok[8] = {};
#pragma omp parallel num_threads(threads)
    {
#ifdef _OPENMP
      ok[omp_get_thread_num()] = shared.build(xm, y, r);
#else
      ok[0] = shared.build(xm, y, r);
#endif
    }
    ASSERT_TRUE(serial.build(xm, y, r));
    for (int t = 0; t < threads; ++t) EXPECT_TRUE(ok[t]) << "thread " << t;
    EXPECT_EQ(shared.row_start(), serial.row_start());
    EXPECT_EQ(shared.partner(), serial.partner());
    EXPECT_EQ(shared.owner(), serial.owner());
    EXPECT_EQ(shared.touch_distance2(), serial.touch_distance2());
    EXPECT_EQ(shared.history(), serial.history());
    EXPECT_EQ(shared.rebuilds(), serial.rebuilds());
    std::size_t carried = 0;
    for (double v : serial.history()) carried += v != 0;
    EXPECT_GT(carried, serial.pair_count() / 2) << "most springs should survive the move";
    EXPECT_LT(carried, serial.pair_count()) << "the move should add pairs";
  }
}

TEST(NativeNeighbourList, ProductionSkinGivesBitwiseTheAllPairsTrajectoryOnAShakenBed) {
  // With skin 100 d every pair of this small bed is listed and the list is never rebuilt: the
  // brute-force reference. Forces sum in the same (i, sorted j) order, so any contact the
  // production list missed, or any history it lost across a rebuild, changes the bits.
  // No spatial re-sort in either: it reorders the additions (spatial_order_test checks it).
  auto spec = small_bed(150, 15);
  spec["native"] = {{"sort_interval", 0}};
  Scene prod = parse_scene(spec);
  spec["native"] = {{"skin_over_d", 10.0}, {"sort_interval", 0}};
  Scene brute = parse_scene(spec);
  auto a = create_native_backend(prod, 1), b = create_native_backend(brute, 1);
  auto run = [](Backend& be) {
    settle(be, 0.1);
    be.start_vibration();
    for (int k = 0; k < 3 * 14270; ++k) be.step();  // three shaken cycles, take-off and landing
  };
  run(*a);
  run(*b);
  ParticleState sa, sb;
  a->read_state(sa);
  b->read_state(sb);
  EXPECT_GT(a->neighbour_rebuilds(), 50);
  EXPECT_LE(b->neighbour_rebuilds(), 2);
  for (std::size_t i = 0; i < sa.size(); ++i) {
    ASSERT_EQ(sa.x[i], sb.x[i]) << "particle " << i;
    ASSERT_EQ(sa.vy[i], sb.vy[i]) << "particle " << i;
    ASSERT_EQ(sa.omega[i], sb.omega[i]) << "particle " << i;
  }
}

/// Mean floor and side-wall vertical force over 20000 steps of a settled bed, in bed weights.
std::pair<double, double> settled_loads(const nlohmann::json& spec) {
  Scene s = parse_scene(spec);
  auto b = create_native_backend(s, 1);
  settle(*b, 0.3);
  b->record_wall_loads(true);
  double fy = 0, side = 0;
  const int steps = 20000;
  for (int k = 0; k < steps; ++k) {
    b->step();
    fy += b->wall_loads()[Wall::Floor].fy / steps;
    side += (b->wall_loads()[Wall::Left].fy + b->wall_loads()[Wall::Right].fy) / steps;
  }
  ParticleState st;
  b->read_state(st);
  double weight = 0;
  for (double m : st.m) weight += m * 9.81;
  return {fy / weight, side / weight};
}

TEST(NativeBed, FloorCarriesTheSettledBedWeightWithFrictionlessWalls) {
  auto spec = small_bed();
  spec["materials"]["particle_wall"]["mu"] = 0;
  auto [floor, side] = settled_loads(spec);
  EXPECT_NEAR(floor, 1.0, 0.005);
  EXPECT_EQ(side, 0.0);
}

TEST(NativeBed, FloorAndFrictionalWallsTogetherCarryTheSettledBedWeight) {
  // With wall friction the side walls take a share of either sign (stuck springs left by the
  // pouring); floor + walls must still balance the weight.
  auto [floor, side] = settled_loads(small_bed());
  EXPECT_NEAR(floor + side, 1.0, 0.005);
}

TEST(NativeBed, ContainerFollowsTheSineExactlyAfterTheRamp) {
  Scene s = parse_scene(small_bed(50, 20));
  auto b = create_native_backend(s, 1);
  b->start_vibration();
  const double a = 1e-3, w = 2 * M_PI * 20;
  double worst = 0;
  for (int k = 1; k <= 5 * 14270; ++k) {
    b->step();
    double t = b->time();
    if (t > 1.0 / 20) worst = std::max(worst, std::abs(b->container().y - a * std::sin(w * t)));
  }
  EXPECT_LT(worst, 1e-9 * a);
}

TEST(NativeBed, NoTangentialHistoryOrRotationWithoutFriction) {
  auto spec = small_bed(50, 20);
  spec["materials"]["particle_particle"]["mu"] = 0;
  spec["materials"]["particle_wall"]["mu"] = 0;
  auto b = create_native_backend(parse_scene(spec), 1);
  EXPECT_FALSE(b->active()["tangential_history"].get<bool>());
  EXPECT_FALSE(b->active()["rotation"].get<bool>());
  auto f = create_native_backend(parse_scene(small_bed(50, 20)), 1);
  EXPECT_TRUE(f->active()["tangential_history"].get<bool>());
  EXPECT_FALSE(f->active()["wall_load_recording"].get<bool>());
}

TEST(NativeBed, SameSpecAndSeedGiveBitwiseIdenticalState) {
  Scene s = parse_scene(small_bed(100, 20));
  auto a = create_native_backend(s, 1), b = create_native_backend(s, 1);
  for (auto* be : {a.get(), b.get()}) {
    settle(*be, 0.05);
    be->start_vibration();
    for (int k = 0; k < 14270; ++k) be->step();
  }
  ParticleState sa, sb;
  a->read_state(sa);
  b->read_state(sb);
  EXPECT_EQ(sa.x, sb.x);
  EXPECT_EQ(sa.vy, sb.vy);
  EXPECT_EQ(sa.omega, sb.omega);
}

}  // namespace
}  // namespace shaker
