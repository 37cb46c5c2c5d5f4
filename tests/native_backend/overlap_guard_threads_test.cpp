// The overlap guard on a real bed: one thread screens the force pass's touching pairs, several
// threads every listed pair (runtime_guard.h, TouchingSeparations). On a bed at rest, whose pairs
// overlap more than its walls, a limit between the two stops both at their first guard step, on
// the same particle, with the same value: the state's largest pair overlap.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

struct Overlaps {
  double pair = 0, wall = 0;  ///< the largest, as fractions of the smaller diameter
};

Overlaps overlaps_of(const ParticleState& s, double width) {
  Overlaps o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = 0.5 * s.d[i];
    o.wall = std::max({o.wall, (r - s.y[i]) / s.d[i], (r - s.x[i]) / s.d[i], (r - (width - s.x[i])) / s.d[i]});
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const double gap = std::hypot(s.x[i] - s.x[j], s.y[i] - s.y[j]) - 0.5 * (s.d[i] + s.d[j]);
      o.pair = std::max(o.pair, -gap / std::min(s.d[i], s.d[j]));
    }
  }
  return o;
}

TEST(NativeOverlapGuard, OneThreadsTouchingPairScreenStopsWhereTheWholeListScreenOfTwoThreadsDoes) {
  nlohmann::json spec = test::small_shaken_bed(60, 8);
  spec["native"] = {{"guard_interval", 8}};
  auto settling = find_backend("native", "/backend").create(parse_scene(spec), 1);
  settling->advance(40000);  // 0.14 s: the bed at rest on the floor
  ASSERT_EQ(settling->failure(), nullptr);
  const nlohmann::json saved = settling->save_state();
  ParticleState rest;
  settling->read_state(rest);
  const Overlaps at_rest = overlaps_of(rest, parse_scene(spec).container.width);
  // The floor is twice as stiff as a pair (Table 1), and carries the bed as the pairs do.
  ASSERT_GT(at_rest.pair, 1.5 * at_rest.wall) << "pairs " << at_rest.pair << ", walls " << at_rest.wall;
  spec["native"]["max_overlap_fraction"] = std::sqrt(at_rest.pair * at_rest.wall);
  const Scene tight = parse_scene(spec);
  std::optional<NumericalFailure> first;
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    auto b = find_backend("native", "/backend").create(tight, threads);
    ASSERT_TRUE(b->restore_state(saved).exact);
    b->advance(100);
    ASSERT_NE(b->failure(), nullptr) << "a pair overlaps more than the limit";
    EXPECT_EQ(b->failure()->kind, "overlap");
    EXPECT_EQ(b->failure()->step, b->steps_taken());
    ParticleState st;
    b->read_state(st);
    const double pair_max = overlaps_of(st, tight.container.width).pair;
    EXPECT_NEAR(b->failure()->value, pair_max, 1e-9 * pair_max);
    if (!first) {
      first = *b->failure();
      continue;
    }
    EXPECT_EQ(b->failure()->step, first->step);
    EXPECT_EQ(b->failure()->particle, first->particle);
    EXPECT_EQ(b->failure()->value, first->value);
  }
}

}  // namespace
}  // namespace shaker
