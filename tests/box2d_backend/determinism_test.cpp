// Two runs of the same spec give bitwise-identical states (same process, fresh worlds).

#include <cstring>

#include <gtest/gtest.h>

#include "box2d_scenes.h"

namespace shaker::test::b2d {
namespace {

ParticleState run_once(const json& spec, WallLoads& loads) {
  auto b = make_backend(spec);
  b->record_wall_loads(true);
  EXPECT_TRUE(run_steps(*b, 1000));
  b->start_vibration();
  EXPECT_TRUE(run_steps(*b, 3000));
  loads = b->wall_loads();
  ParticleState s;
  b->read_state(s);
  return s;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Box2DDeterminism, SameSpecGivesBitwiseIdenticalState) {
  json spec = bed(60, 10, 0.8, 1.0, 1.0);
  spec["vibration"] = {{"frequency", 20}, {"gamma", 2.0}, {"ramp_cycles", 0.5}};
  WallLoads la, lb;
  ParticleState a = run_once(spec, la), b = run_once(spec, lb);
  EXPECT_TRUE(same_bits(a.x, b.x));
  EXPECT_TRUE(same_bits(a.y, b.y));
  EXPECT_TRUE(same_bits(a.vx, b.vx));
  EXPECT_TRUE(same_bits(a.vy, b.vy));
  EXPECT_TRUE(same_bits(a.omega, b.omega));
  for (int w = 0; w < 3; ++w) {
    EXPECT_EQ(la.wall[w].fx, lb.wall[w].fx);
    EXPECT_EQ(la.wall[w].fy, lb.wall[w].fy);
    EXPECT_EQ(la.wall[w].contacts, lb.wall[w].contacts);
  }
}

}  // namespace
}  // namespace shaker::test::b2d
