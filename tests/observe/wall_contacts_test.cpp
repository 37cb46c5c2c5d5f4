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
  // towards the floor), k = 505 (impact: its own class), k = 600 (rest).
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
  EXPECT_DOUBLE_EQ(j["onsets_falling_per_cycle"].get<double>(), 3);
  EXPECT_DOUBLE_EQ(j["onsets_impact_per_cycle"].get<double>(), 1);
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
  // Durations: the four classes fill the cycle; impact = the 20 impact steps and the 3 steps of the
  // floor excess's trailing mean (11.5 deg), resting = the rest of the contact (138.5 deg).
  const double rise = j["rising_deg"].get<double>(), fall = j["falling_deg"].get<double>();
  EXPECT_NEAR(rise + fall + j["resting_deg"].get<double>() + j["impact_deg"].get<double>(), 360, 1e-9);
  EXPECT_NEAR(j["resting_deg"].get<double>(), 138.5, 1e-9);
  EXPECT_NEAR(j["impact_deg"].get<double>(), 11.5, 1e-9);
  // Rates per second of each class.
  const double T = run.ctx.period;
  EXPECT_NEAR(j["onsets_rising_per_s"].get<double>(), 2 / (rise / 360 * T), 1e-6);
  EXPECT_NEAR(j["onsets_impact_per_s"].get<double>(), 1 / (11.5 / 360 * T), 1e-6);
  // Shares of the wall-contact time: 4 contacts in flight, 5 otherwise.
  const double contact_time = 4 * 210 + 5 * 150;
  EXPECT_NEAR(j["resting_contact_time_fraction"].get<double>(), 5 * 138.5 / contact_time, 1e-9);
  EXPECT_NEAR(j["impact_contact_time_fraction"].get<double>(), 5 * 11.5 / contact_time, 1e-9);
  // Rising against falling under the four definitions; identical cycles decide each one.
  const auto& rvf = j["rising_vs_falling"];
  EXPECT_DOUBLE_EQ(rvf["per_cycle_impact_apart"]["rising_minus_falling"].get<double>(), -1);
  EXPECT_DOUBLE_EQ(rvf["per_cycle_impact_as_falling"]["rising_minus_falling"].get<double>(), -2);
  EXPECT_EQ(rvf["per_cycle_impact_apart"]["verdict"], "falling");
  const double rate_apart = 2 / (rise / 360 * T) - 3 / (fall / 360 * T);
  const double rate_with = 2 / (rise / 360 * T) - 4 / ((fall + 11.5) / 360 * T);
  EXPECT_NEAR(rvf["per_s_impact_apart"]["rising_minus_falling"].get<double>(), rate_apart, 1e-6);
  EXPECT_NEAR(rvf["per_s_impact_as_falling"]["rising_minus_falling"].get<double>(), rate_with, 1e-6);
  const bool all_falling = rate_apart < 0 && rate_with < 0;
  EXPECT_EQ(rvf["under_every_definition"], all_falling ? "falling" : "depends_on_definition");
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
