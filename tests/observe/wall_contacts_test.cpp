// Side-wall contacts and collision onsets, classified by the bed's motion relative to the container.

#include <gtest/gtest.h>

#include "observe/synthetic_bed.h"
#include "observe/wall_contacts.h"

namespace shaker {
namespace {

TEST(ObserveWallContacts, OnsetsAreSplitByTheBedMotionRelativeToTheContainer) {
  test::SyntheticRun run;
  run.ctx = test::table1_context(720, 12);
  test::BedCycle bed;
  bed.build(run);
  // Onsets at known steps: k = 200 (100 deg, bed rising after take-off), k = 480 (240 deg, falling
  // towards the floor), k = 505 (impact: still moving down relative to the floor), k = 600 (rest).
  run.loads = [&](long, long k, WallLoads& l) {
    bed.loads(k, l, run.ctx.mu_pw);
    l[Wall::Left].contacts = 3, l[Wall::Right].contacts = bed.window(k) == test::BedCycle::Flight ? 1 : 2;
    if (k == 200) l[Wall::Left].onsets = 1, l[Wall::Right].onsets = 1;
    if (k == 480) l[Wall::Left].onsets = 3;
    if (k == 505) l[Wall::Right].onsets = 1;
    if (k == 600) l[Wall::Left].onsets = 4;
  };
  run.state = [&](long c, long k, ParticleState& s) { bed.state(run, c, k, s); };
  // The synthetic bed really rises at 100 deg and falls at 240 deg.
  ASSERT_GT(bed.V[200] - run.container(0, 200).vy, 0);
  ASSERT_LT(bed.V[480] - run.container(0, 480).vy, 0);

  WallContacts obs;
  run.drive({&obs});
  const nlohmann::json j = obs.finish();
  EXPECT_DOUBLE_EQ(j["onsets_rising_per_cycle"].get<double>(), 2);
  EXPECT_DOUBLE_EQ(j["onsets_falling_per_cycle"].get<double>(), 4);
  EXPECT_DOUBLE_EQ(j["onsets_resting_per_cycle"].get<double>(), 4);
  EXPECT_DOUBLE_EQ(j["onsets_total_per_cycle"].get<double>(), 10);
  EXPECT_DOUBLE_EQ(j["onsets_left_per_cycle"].get<double>(), 8);
  EXPECT_DOUBLE_EQ(j["onsets_right_per_cycle"].get<double>(), 2);
  // Against phase: onsets per cycle in the 5-degree bins of the four steps.
  ASSERT_EQ(j["per_cycle"].size(), 72u);
  ASSERT_EQ(j["phase_deg"].size(), 72u);
  for (int b = 0; b < 72; ++b) {
    const double expect = b == 19 ? 2 : b == 47 ? 3 : b == 50 ? 1 : b == 59 ? 4 : 0;
    EXPECT_DOUBLE_EQ(j["per_cycle"][b].get<double>(), expect) << "bin " << b;
    EXPECT_DOUBLE_EQ(j["contacts_mean"][b].get<double>(), b >= 8 && b < 50 ? 4 : 5) << "bin " << b;
  }
  // Durations: rising + falling + resting = 360 degrees; resting = the rest window (140 deg).
  const double sum = j["rising_deg"].get<double>() + j["falling_deg"].get<double>() + j["resting_deg"].get<double>();
  EXPECT_NEAR(sum, 360, 1e-9);
  EXPECT_NEAR(j["resting_deg"].get<double>(), 140, 1e-9);
  EXPECT_TRUE(j["ci95"]["onsets_rising_per_cycle"].is_array());
  EXPECT_TRUE(j["ci95"]["onsets_falling_per_cycle"].is_array());
}

TEST(ObserveWallContacts, StaticSceneIsNotApplicable) {
  RunContext ctx;
  WallContacts obs;
  obs.begin(ctx);
  EXPECT_FALSE(obs.finish()["applicable"].get<bool>());
}

}  // namespace
}  // namespace shaker
