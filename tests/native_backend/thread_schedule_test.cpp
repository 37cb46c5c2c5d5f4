// The thread schedule on its own: the row split covers every row once in ascending blocks, and
// what it marks is what the force pass needs: every particle another block's thread reads is a
// boundary particle, every earlier row with a partner in a block is at or after the block's
// earlier_from, and with springs a block's rows from deferred_from on are those a later block reads.

#include <vector>

#include <gtest/gtest.h>

#include "native_backend/neighbour_list.h"
#include "native_backend/thread_schedule.h"
#include "scene/packing.h"

namespace shaker::native {
namespace {

NeighbourList random_list(int n, bool history, std::vector<double>& x, std::vector<double>& y, std::vector<double>& r) {
  Rng rng(5);
  x.resize(n), y.resize(n), r.resize(n);
  for (int i = 0; i < n; ++i) x[i] = rng.uniform(0, 0.04), y[i] = rng.uniform(0, 0.02), r[i] = rng.uniform(4.5e-4, 5.5e-4);
  NeighbourList nl(3e-4, history);
  EXPECT_TRUE(nl.build(x, y, r));
  return nl;
}

TEST(NativeThreadSchedule, SplitsCoverTheRowsAndMarkWhatOtherBlocksRead) {
  const int n = 1500;
  std::vector<double> x, y, r;
  for (bool history : {false, true}) {
    SCOPED_TRACE(history);
    NeighbourList nl = random_list(n, history, x, y, r);
    ThreadSchedule s(3);
    for (long step = 0; step < 5 * 64; step += 64) {  // a new scrambled cut each window
      s.update(nl, n, ThreadSplit::Scrambled, step);
      ASSERT_EQ(s.row_split.size(), 4u);
      EXPECT_EQ(s.row_split.front(), 0u);
      EXPECT_EQ(s.row_split.back(), static_cast<std::size_t>(n));
      for (std::size_t t = 0; t < 3; ++t) ASSERT_LE(s.row_split[t], s.row_split[t + 1]);
      std::vector<int> block(n);
      for (std::size_t t = 0; t < 3; ++t)
        for (std::size_t i = s.row_split[t]; i < s.row_split[t + 1]; ++i) block[i] = static_cast<int>(t);
      std::vector<char> boundary(n, 0);
      for (const auto& b : s.boundary)
        for (std::int32_t i : b) boundary[static_cast<std::size_t>(i)] = 1;
      for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
        for (std::int32_t k = nl.row_start()[i]; k < nl.row_start()[i + 1]; ++k) {
          const auto j = static_cast<std::size_t>(nl.partner()[static_cast<std::size_t>(k)]);
          if (block[j] == block[i]) continue;
          ASSERT_GT(block[j], block[i]) << "a half list's partner is a later particle";
          EXPECT_TRUE(boundary[i] && boundary[j]) << i << " " << j;
          EXPECT_LE(s.earlier_from[static_cast<std::size_t>(block[j])], i);
          const std::size_t d = s.deferred_from[static_cast<std::size_t>(block[i])];
          if (history) {
            EXPECT_LE(d, i) << "its spring is read by a later block: deferred";
          }
        }
      for (std::size_t t = 0; t < 3; ++t) {
        EXPECT_GE(s.earlier_from[t], t ? s.earlier_from[t - 1] : 0u);
        EXPECT_LE(s.earlier_from[t], s.row_split[t]);
        if (!history) {
          EXPECT_EQ(s.deferred_from[t], s.row_split[t + 1]) << "nothing to defer without springs";
        }
      }
    }
    EXPECT_EQ(s.resplits, 5);
  }
}

}  // namespace
}  // namespace shaker::native
