// The timed bed: every stretch starts from the warmed state, so repeats, and the bare and the
// observed timings, time the same cycles of the same bed (on the native backend, the same bits:
// the same contacts and list rebuilds each time).

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "bench/bed_bench.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

TEST(BedBench, EveryTimedStretchStartsFromTheWarmedStateSoBareAndObservedTimeTheSameCycles) {
  nlohmann::json spec = test::small_shaken_bed(50, 8);
  spec["time_step"] = {{"dt", 4e-6}};
  spec["run"]["settle"] = {{"min_time", 0.02}, {"max_time", 0.05}};
  spec["run"]["warmup_cycles"] = 2;
  const Scene scene = parse_scene(spec);
  BedBench bed(scene, find_backend("native", "/backend"), 1);
  const CycleTiming a = bed.time_cycles(1, false);
  const CycleTiming b = bed.time_cycles(1, true);
  const CycleTiming c = bed.time_cycles(1, false);
  ASSERT_GT(a.contacts_per_particle_step, 0);
  // A bed that went on from where the last stretch ended would touch differently each cycle.
  EXPECT_EQ(a.contacts_per_particle_step, b.contacts_per_particle_step);
  EXPECT_EQ(a.contacts_per_particle_step, c.contacts_per_particle_step);
  EXPECT_EQ(a.rebuilds, b.rebuilds);
  EXPECT_EQ(a.rebuilds, c.rebuilds);
  EXPECT_EQ(a.steps, bed.steps_per_cycle());
}

}  // namespace
}  // namespace shaker
