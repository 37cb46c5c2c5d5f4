// The container's state a native backend reports between steps (what observers read each step) is
// the vibration's closed form y = A sin(omega tau), v = dy/dt at the backend's time: before shaking
// starts, at its start, through the ramp, and after a restore.

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "scene/container_motion.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

void expect_closed_form(const Backend& b, const ContainerMotion& m) {
  const ContainerState c = b.container();
  EXPECT_EQ(c.y, m.y(b.time())) << "t = " << b.time();
  EXPECT_EQ(c.vy, m.v(b.time())) << "t = " << b.time();
}

TEST(NativeContainerState, IsTheVibrationsClosedFormAtTheBackendsTimeBeforeDuringAndAfterARestore) {
  const Scene scene = parse_scene(test::small_shaken_bed(30, 8));
  auto b = find_backend("native", "/backend").create(scene, 1);
  ContainerMotion m(scene.vibration);
  b->advance(50);
  expect_closed_form(*b, m);
  EXPECT_EQ(b->container().y, 0);
  b->start_vibration();
  m.start(b->time());
  expect_closed_form(*b, m);  // no step since the start: the force pass's copy is of the still container
  const long spc = std::lround(1.0 / scene.vibration.frequency / b->dt());
  for (long k = 0; k < spc / 3; k += 97) {
    b->advance(97);
    expect_closed_form(*b, m);
  }
  EXPECT_NE(b->container().y, 0);
  const nlohmann::json saved = b->save_state();
  b->advance(13);
  ASSERT_TRUE(b->restore_state(saved).exact);
  expect_closed_form(*b, m);
}

}  // namespace
}  // namespace shaker
