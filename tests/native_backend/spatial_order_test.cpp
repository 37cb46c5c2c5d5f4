// Spatial re-sorting of the native arrays (native_backend/spatial_order.h): the order is a
// permutation by grid column then row; renaming the neighbour list keeps every pair and its
// tangential spring; and a run that re-sorts at every rebuild is the same physics as one that
// never does, to rounding, with springs engaged, while observers still see spawn order.

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <gtest/gtest.h>

#include "native_backend/native_backend.h"
#include "native_backend/neighbour_list.h"
#include "native_backend/spatial_order.h"
#include "scene/packing.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

TEST(SpatialOrder, IsAPermutationOrderedByColumnThenRow) {
  // Four cells of side 1: (0,0) (0,1) (1,0) (1,1) in column-major order.
  const std::vector<double> x = {1.5, 0.2, 1.2, 0.7, 0.1};
  const std::vector<double> y = {0.1, 1.5, 1.6, 0.3, 0.2};
  const auto order = native::spatial_order(x, y, 1.0);
  EXPECT_EQ(order, (std::vector<std::int32_t>{3, 4, 1, 0, 2}));  // col 0: (0.7,0.3), (0.1,0.2) [row 0], (0.2,1.5); col 1
  const auto where = native::inverse_order(order);
  for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(where[static_cast<std::size_t>(order[k])], static_cast<int>(k));
}

TEST(SpatialOrder, ARenamedListKeepsEveryPairAndItsSpring) {
  Rng rng(5);
  const std::size_t n = 300;
  std::vector<double> x(n), y(n), r(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = rng.uniform(0, 0.02), y[i] = rng.uniform(0, 0.02), r[i] = rng.uniform(0.45e-3, 0.55e-3);
  native::NeighbourList nl(2e-4, true);
  ASSERT_TRUE(nl.build(x, y, r));
  // A spring value unique to each unordered pair (of the original names).
  auto spring = [](std::int32_t a, std::int32_t b) { return 1e-9 * (std::min(a, b) * 1000 + std::max(a, b)); };
  for (std::size_t i = 0; i < n; ++i)
    for (std::int32_t k = nl.row_start()[i]; k < nl.row_start()[i + 1]; ++k)
      nl.history()[static_cast<std::size_t>(k)] = spring(static_cast<std::int32_t>(i), nl.partner()[static_cast<std::size_t>(k)]);
  const std::size_t pairs = nl.pair_count();

  const auto order = native::spatial_order(x, y, 1.2e-3);
  const auto where = native::inverse_order(order);
  nl.renumber(where);
  std::vector<double> xs, ys, rs;
  native::apply_order(x, order, xs), native::apply_order(y, order, ys), native::apply_order(r, order, rs);
  ASSERT_TRUE(nl.build(x, y, r));  // the merge must find every renamed pair
  ASSERT_EQ(nl.pair_count(), pairs);
  for (std::size_t i = 0; i < n; ++i)
    for (std::int32_t k = nl.row_start()[i]; k < nl.row_start()[i + 1]; ++k) {
      const std::int32_t j = nl.partner()[static_cast<std::size_t>(k)];
      ASSERT_LT(static_cast<std::int32_t>(i), j);
      EXPECT_EQ(nl.history()[static_cast<std::size_t>(k)], spring(order[i], order[static_cast<std::size_t>(j)]));
    }
}

Scene compressed_frictional_lattice(int sort_interval) {
  // Every particle touches its neighbours from the first step (pitch 0.995 d_mean), Table 1
  // friction; skin 0, so the list is rebuilt, and with sort_interval 1 the arrays re-sorted, at
  // every step while the lattice expands.
  nlohmann::json j = test::compressed_lattice(3, true);
  j["native"] = {{"skin_over_d", 0.0}, {"sort_interval", sort_interval}};
  return parse_scene(j);
}

TEST(SpatialOrder, ARunThatReSortsAtEveryRebuildIsTheSamePhysicsToRounding) {
  auto plain = create_native_backend(compressed_frictional_lattice(0), 1);
  auto sorted = create_native_backend(compressed_frictional_lattice(1), 1);
  for (int k = 0; k < 30; ++k) plain->step(), sorted->step();
  EXPECT_GT(sorted->active()["spatial_sort"]["sorts"].get<long>(), 20);
  EXPECT_EQ(plain->active()["spatial_sort"]["sorts"].get<long>(), 0);
  EXPECT_EQ(plain->contact_count(), sorted->contact_count());
  ParticleState a, b;
  plain->read_state(a);
  sorted->read_state(b);
  EXPECT_EQ(a.d, b.d) << "read_state must give spawn order";
  double dx = 0, dv = 0, dw = 0, wmax = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    dx = std::max(dx, std::abs(a.x[i] - b.x[i]) + std::abs(a.y[i] - b.y[i]));
    dv = std::max(dv, std::abs(a.vx[i] - b.vx[i]) + std::abs(a.vy[i] - b.vy[i]));
    dw = std::max(dw, std::abs(a.omega[i] - b.omega[i]));
    wmax = std::max(wmax, std::abs(a.omega[i]));
  }
  // A spring lost at a sort would change the spins by about k_t xi dt r / I per step: orders above
  // rounding (the spins here are ~1 rad/s).
  EXPECT_GT(wmax, 1e-2) << "the springs should be loaded";
  EXPECT_LT(dx, 1e-15) << "m; positions are ~1e-2 m";
  EXPECT_LT(dv, 1e-12);
  EXPECT_LT(dw, 1e-9 * wmax);
}

}  // namespace
}  // namespace shaker
