// The native step defers its second half kick to the next step's first sweep over the particles.
// What an observer reads between steps must be the velocity-Verlet state all the same: checked
// against the closed form of free fall, and bitwise against a run that kicks at every step (a
// guard check at every step forces the kick).

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "native_backend/native_backend.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

TEST(NativeDeferredKick, FreeFallVelocityBetweenStepsIsVelocityVerletsClosedForm) {
  // One particle high above the floor, spinning, no contact: velocity Verlet gives
  // v_n = v0 - g n dt and y_n = y0 + v0 n dt - g (n dt)^2 / 2 exactly (to rounding); a kick
  // missing from read_state would show as g dt / 2 = 1.7e-5 m/s.
  const double g = 9.81, v0 = 0.3;
  nlohmann::json j = test::single_particle_on_floor(1e-3, 0.5, 0.0, v0, 7.0, g);
  j["native"] = {{"guard_interval", 1000}};
  const Scene s = parse_scene(j);
  auto b = create_native_backend(s, 1);
  ParticleState st;
  for (long n = 1; n <= 2500; ++n) {
    b->step();
    if (n % 97 != 0 && n != 2500) continue;
    b->read_state(st);
    const double t = static_cast<double>(n) * b->dt();
    ASSERT_NEAR(st.vy[0], v0 - g * t, 1e-12) << "step " << n;
    ASSERT_NEAR(st.y[0], 0.5 + v0 * t - 0.5 * g * t * t, 1e-12) << "step " << n;
    ASSERT_EQ(st.omega[0], 7.0) << "no torque in flight";
  }
}

Scene shaken_bed(int guard_interval) {
  nlohmann::json j = test::small_shaken_bed(300, 15);
  j["native"] = {{"guard_interval", guard_interval}};
  return parse_scene(j);
}

TEST(NativeDeferredKick, ShakenBedReadsTheSameBitsAsAKickAtEveryStep) {
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    auto eager = create_native_backend(shaken_bed(1), threads);
    auto deferred = create_native_backend(shaken_bed(1000), threads);
    ParticleState a, b;
    long most_contacts = 0;
    for (long n = 1; n <= 26000; ++n) {  // 20000 steps of settling from the packing, then shaken
      if (n == 20000) eager->start_vibration(), deferred->start_vibration();
      eager->step();
      deferred->step();
      most_contacts = std::max(most_contacts, deferred->contact_count());
      if (n % 1999 != 0) continue;
      eager->read_state(a);
      deferred->read_state(b);
      ASSERT_EQ(a.x, b.x) << "step " << n;
      ASSERT_EQ(a.vx, b.vx) << "step " << n;
      ASSERT_EQ(a.vy, b.vy) << "step " << n;
      ASSERT_EQ(a.omega, b.omega) << "step " << n;
    }
    EXPECT_GT(most_contacts, 300) << "the bed should come into contact";
  }
}

}  // namespace
}  // namespace shaker
