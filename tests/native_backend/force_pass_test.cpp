// The touch test of the pair pass (AVX-512 when the build has it: gathers or, when eight entries
// span fewer than eight rows, a masked load and a permute; else a scalar loop) against a plain
// loop over the entries: the same touching entries in the same order, separated springs dropped.
// The accumulation of the touching pairs' forces against a plain loop over rows: the same bits.

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "native_backend/force_pass.h"
#include "native_backend/neighbour_list.h"
#include "scene/packing.h"

namespace shaker::native {
namespace {

TEST(NativeTouchTest, CompactsExactlyTheOverlappingEntriesAndDropsSeparatedSprings) {
  // Dense and sparse regions: short rows (the permute path) and rows far apart in index (the
  // gather path); some particles isolated, so some rows are empty.
  Rng rng(11);
  const int n = 2000;
  std::vector<double> x(n), y(n), r(n);
  for (int i = 0; i < n; ++i) {
    const double spread = i < n / 2 ? 0.02 : 0.08;
    x[i] = rng.uniform(0, spread), y[i] = rng.uniform(0, 0.02), r[i] = rng.uniform(4.5e-4, 5.5e-4);
  }
  NeighbourList nl(3e-4, true);
  ASSERT_TRUE(nl.build(x, y, r));
  const auto m = static_cast<std::int32_t>(nl.pair_count());
  ASSERT_GT(m, 1000);
  std::vector<double> xi(static_cast<std::size_t>(m));
  for (std::int32_t k = 0; k < m; ++k) xi[static_cast<std::size_t>(k)] = rng.uniform(-1e-6, 1e-6);

  // The reference: one entry at a time.
  std::vector<std::int32_t> want;
  std::vector<double> want_xi = xi;
  for (std::int32_t k = 0; k < m; ++k) {
    const std::int32_t i = nl.owner()[static_cast<std::size_t>(k)], j = nl.partner()[static_cast<std::size_t>(k)];
    const double dx = x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(j)];
    const double dy = y[static_cast<std::size_t>(i)] - y[static_cast<std::size_t>(j)];
    const double rs = r[static_cast<std::size_t>(i)] + r[static_cast<std::size_t>(j)];
    if (dx * dx + dy * dy < rs * rs) want.push_back(k);
    else want_xi[static_cast<std::size_t>(k)] = 0;
  }
  ASSERT_GT(want.size(), 100u);
  ASSERT_LT(want.size(), static_cast<std::size_t>(m));

  // Over the whole list and over a block starting mid-row; the block's springs and its touching
  // entries are numbered from its first entry (a segment copy can stand in for the list's array).
  for (std::int32_t k0 : {0, 37}) {
    SCOPED_TRACE(k0);
    std::vector<double> got_xi = xi;
    std::vector<std::int32_t> hit(static_cast<std::size_t>(m + 8)), hi(hit.size()), hj(hit.size());
    std::vector<double> hdx(hit.size()), hdy(hit.size());
    const std::size_t hits = touching_entries<true>(x.data(), y.data(), nl.touch_distance2().data(), nl.owner().data(),
                                                    nl.partner().data(), got_xi.data() + k0, k0, m, hit.data(), hi.data(), hj.data(), hdx.data(), hdy.data());
    std::vector<std::int32_t> expected;
    for (std::int32_t k : want)
      if (k >= k0) expected.push_back(k);
    ASSERT_EQ(hits, expected.size());
    for (std::size_t h = 0; h < hits; ++h) {
      ASSERT_EQ(hit[h] + k0, expected[h]) << "hit " << h;
      EXPECT_EQ(hi[h], nl.owner()[static_cast<std::size_t>(expected[h])]);
      EXPECT_EQ(hj[h], nl.partner()[static_cast<std::size_t>(expected[h])]);
    }
    for (std::int32_t k = k0; k < m; ++k) EXPECT_EQ(got_xi[static_cast<std::size_t>(k)], want_xi[static_cast<std::size_t>(k)]) << k;
  }
}


#if defined(__AVX__)
TEST(NativePairAccumulation, WithoutABranchPerRowAddsTheBitsOfARowByRowLoop) {
  // Touching pairs of a half list in row order (partner later than owner): rows of one to four
  // pairs, rows without any, partners shared by several rows, springs to store.
  Rng rng(5);
  const int n = 400;
  TouchingPairs tp;
  std::vector<std::int32_t> owners, partners;
  for (std::int32_t i = 0; i + 1 < n; ++i) {
    if (rng.uniform(0, 1) < 0.3) continue;
    const int pairs = 1 + static_cast<int>(rng.uniform(0, 4));
    for (int q = 0; q < pairs; ++q)
      owners.push_back(i), partners.push_back(std::min(n - 1, i + 1 + static_cast<std::int32_t>(rng.uniform(0, 30))));
  }
  const std::size_t hits = owners.size();
  ASSERT_GT(hits, 300u);
  tp.reserve(hits + 8);
  for (std::size_t h = 0; h < hits; ++h) {
    tp.entry[h] = static_cast<std::int32_t>(h), tp.i[h] = owners[h], tp.j[h] = partners[h];
    tp.fx[h] = rng.uniform(-1, 1), tp.fy[h] = rng.uniform(-1, 1);
    tp.tq_i[h] = rng.uniform(-1e-3, 1e-3), tp.tq_j[h] = rng.uniform(-1e-3, 1e-3), tp.xi[h] = rng.uniform(-1e-6, 1e-6);
  }
  tp.i[hits] = -1;  // the sentinel pair_forces sets
  std::vector<ForceTorque> start(n);
  for (auto& f : start) f = ForceTorque{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1e-3, 1e-3), 0};

  // The reference: each row's own sum from zero, its partners' shares subtracted as they come,
  // the sum added to the owner at the row's end.
  std::vector<ForceTorque> want = start;
  std::vector<double> want_xi(hits);
  for (std::size_t h = 0; h < hits;) {
    const auto i = static_cast<std::size_t>(owners[h]);
    double sx = 0, sy = 0, st = 0;
    for (; h < hits && static_cast<std::size_t>(owners[h]) == i; ++h) {
      const auto j = static_cast<std::size_t>(partners[h]);
      sx += tp.fx[h], sy += tp.fy[h], st += -tp.tq_i[h];
      want[j].x -= tp.fx[h], want[j].y -= tp.fy[h], want[j].t -= tp.tq_j[h];
      want_xi[h] = tp.xi[h];
    }
    want[i].x += sx, want[i].y += sy, want[i].t += st;
  }

  std::vector<ForceTorque> got = start, got_bounded = start;
  std::vector<double> got_xi(hits, 0.0), got_bounded_xi(hits, 0.0);
  accumulate_pairs_unbounded<true, true>(tp, hits, got_xi.data(), got.data());
  accumulate_pairs<true, true, true>(tp, hits, n, got_bounded_xi.data(), got_bounded.data());
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    EXPECT_EQ(got[u].x, want[u].x) << i;
    EXPECT_EQ(got[u].y, want[u].y) << i;
    EXPECT_EQ(got[u].t, want[u].t) << i;
    EXPECT_EQ(got_bounded[u].x, want[u].x) << i;
    EXPECT_EQ(got_bounded[u].t, want[u].t) << i;
  }
  EXPECT_EQ(got_xi, want_xi);
  EXPECT_EQ(got_bounded_xi, want_xi);
}
#endif

}  // namespace
}  // namespace shaker::native
