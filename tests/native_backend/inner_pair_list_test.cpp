// The inner pair list against the neighbour list it is made from: exactly the entries whose gap
// is below the inner skin, in the list's order; the springs of the others dropped (x 0, so -0
// for a negative one, as the touch test drops them), its own springs copied and written back.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "native_backend/inner_pair_list.h"
#include "native_backend/integrator.h"
#include "native_backend/neighbour_list.h"
#include "native_backend/particle_arrays.h"
#include "scene/packing.h"

namespace shaker::native {
namespace {

TEST(InnerPairList, KeepsTheEntriesWithinTheInnerSkinInOrderAndDropsTheOthersSprings) {
  Rng rng(5);
  const std::size_t n = 1500;
  ParticleArrays p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    p.x[i] = rng.uniform(0, 0.03), p.y[i] = rng.uniform(0, 0.02), p.r[i] = rng.uniform(4.5e-4, 5.5e-4);
  const double skin = 2e-4, inner_skin = 2e-5;
  NeighbourList nl(skin, true);
  ASSERT_TRUE(nl.build(p.x, p.y, p.r));
  const std::size_t m = nl.pair_count();
  for (std::size_t k = 0; k < m; ++k) nl.history()[k] = rng.uniform(-1e-6, 1e-6);
  const std::vector<double> before = nl.history();

  InnerPairList inner(inner_skin);
  EXPECT_TRUE(inner.stale(nl));
  inner.make(nl, p);
  EXPECT_FALSE(inner.stale(nl));

  // The reference: the list's entries, one at a time.
  std::vector<std::size_t> want;
  for (std::size_t i = 0; i < n; ++i)
    for (auto k = static_cast<std::size_t>(nl.row_start()[i]); k < static_cast<std::size_t>(nl.row_start()[i + 1]); ++k) {
      const auto j = static_cast<std::size_t>(nl.partner()[k]);
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], cut = std::sqrt(nl.touch_distance2()[k]) + inner_skin;
      if (dx * dx + dy * dy < cut * cut) want.push_back(k);
    }
  ASSERT_GT(want.size(), 200u);
  ASSERT_LT(want.size(), m);  // some entries are left out
  ASSERT_EQ(inner.pair_count(), want.size());
  ASSERT_EQ(inner.row_start().size(), n + 1);
  std::vector<char> kept(m, 0);
  for (std::size_t e = 0; e < want.size(); ++e) {
    const std::size_t k = want[e];
    kept[k] = 1;
    EXPECT_EQ(inner.owner()[e], nl.owner()[k]) << e;
    EXPECT_EQ(inner.partner()[e], nl.partner()[k]) << e;
    EXPECT_EQ(inner.touch_distance2()[e], nl.touch_distance2()[k]) << e;
    EXPECT_EQ(inner.history()[e], before[k]) << e;
  }
  for (std::size_t i = 0; i < n; ++i)
    for (auto e = inner.row_start()[i]; e < inner.row_start()[i + 1]; ++e)
      EXPECT_EQ(inner.owner()[static_cast<std::size_t>(e)], static_cast<std::int32_t>(i));
  for (std::size_t k = 0; k < m; ++k) {
    if (kept[k]) continue;
    EXPECT_EQ(nl.history()[k], 0.0) << k;
    EXPECT_EQ(std::signbit(nl.history()[k]), std::signbit(before[k])) << k;  // before * 0
  }

  // Springs changed in the inner list reach the neighbour list; a rebuild of it makes the inner
  // list stale.
  for (std::size_t e = 0; e < inner.pair_count(); ++e) inner.history()[e] = 1e-7 * static_cast<double>(e + 1);
  inner.release(nl);
  for (std::size_t e = 0; e < want.size(); ++e) EXPECT_EQ(nl.history()[want[e]], 1e-7 * static_cast<double>(e + 1));
  EXPECT_TRUE(inner.stale(nl));
  inner.make(nl, p);
  ASSERT_TRUE(nl.build(p.x, p.y, p.r));
  EXPECT_TRUE(inner.stale(nl));
}

TEST(InnerPairList, AMoveOfHalfTheInnerSkinCallsForANewList) {
  ParticleArrays p;
  p.resize(2);
  p.x = {0.0, 1.02e-3}, p.y = {0.0, 0.0}, p.r = {5e-4, 5e-4};
  NeighbourList nl(2e-4, true);
  ASSERT_TRUE(nl.build(p.x, p.y, p.r));
  InnerPairList inner(4e-5);
  inner.make(nl, p);
  EXPECT_EQ(inner.pair_count(), 1u);  // gap 2e-5 < 4e-5
  EXPECT_FALSE(inner.must_remake(nl));
  // The threshold (inner skin / 2)^2, a hair below: a move of exactly half the skin is caught.
  EXPECT_LT(inner.remake_threshold2(), 0.25 * 4e-5 * 4e-5);
  EXPECT_GT(inner.remake_threshold2(), 0.99 * 0.25 * 4e-5 * 4e-5);
  inner.moved();
  EXPECT_TRUE(inner.must_remake(nl));
  p.x[1] = 1.08e-3;  // gap 8e-5: left out of a new list, its spring dropped
  nl.history()[0] = 3e-7;
  inner.make(nl, p);
  EXPECT_EQ(inner.pair_count(), 0u);
  EXPECT_EQ(nl.history()[0], 0.0);
}


TEST(InnerPairList, BoundsTheNeighbourListsMoveByTheLargestOffsetWhenMade) {
  // The inner list made when one particle has moved 0.3 of the skin from the neighbour list's
  // reference: its move test then bounds every move from that reference by 0.3 + 0.05 skins (the
  // remake threshold is half the inner skin, a tenth of the skin here).
  const std::size_t n = 200;
  ParticleArrays p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) p.x[i] = 3e-3 * static_cast<double>(i % 20), p.y[i] = 3e-3 * static_cast<double>(i / 20), p.r[i] = 5e-4;
  const double skin = 2e-4;
  NeighbourList nl(skin, true);
  ASSERT_TRUE(nl.build(p.x, p.y, p.r));
  InnerPairList inner(0.1 * skin);
  EXPECT_FALSE(inner.bounds_outer_move(INFINITY)) << "no list made: nothing is bounded";
  p.x[17] += 0.3 * skin;
  inner.make(nl, p);
  const double bound = 0.3 * skin + std::sqrt(inner.remake_threshold2());
  EXPECT_TRUE(inner.bounds_outer_move(std::pow(1.001 * bound, 2)));
  EXPECT_FALSE(inner.bounds_outer_move(std::pow(0.999 * bound, 2)));
  EXPECT_FALSE(inner.bounds_outer_move(std::pow(0.2 * skin, 2))) << "a limit below the offset itself";

  // The kick-drift sweep's outer test, alone: the same strict comparison.
  const double* xr = nl.x_ref();
  const double* yr = nl.y_ref();
  const double moved2 = std::pow(p.x[17] - xr[17], 2);
  EXPECT_TRUE(moved_past(0, n, p.x.data(), p.y.data(), xr, yr, std::nextafter(moved2, 0.0)));
  EXPECT_FALSE(moved_past(0, n, p.x.data(), p.y.data(), xr, yr, moved2));
  EXPECT_FALSE(moved_past(0, 17, p.x.data(), p.y.data(), xr, yr, 0.0)) << "only particle 17 moved";
}

}  // namespace
}  // namespace shaker::native
