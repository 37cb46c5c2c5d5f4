// Fig. 4 wall shear on a prescribed, momentum-consistent force series with known answers.

#include <gtest/gtest.h>

#include "observe/synthetic_bed.h"
#include "observe/wall_shear.h"

namespace shaker {
namespace {

struct Fixture {
  test::SyntheticRun run;
  test::BedCycle bed;
  explicit Fixture(long impact_steps = 20, int cycles = 20) {
    run.ctx = test::table1_context(720, cycles);
    bed.impact_steps = impact_steps;
    bed.build(run);
    run.loads = [this](long, long k, WallLoads& l) { bed.loads(k, l, run.ctx.mu_pw); };
    run.state = [this](long c, long k, ParticleState& s) { bed.state(run, c, k, s); };
  }
};

TEST(ObserveWallShear, PrescribedForceSeriesGivesProfileImpulsesWindowsAndNet) {
  Fixture fx;
  WallShear obs;
  fx.run.drive({&obs});
  const nlohmann::json j = obs.finish();
  const double Mg = fx.run.ctx.bed_mass * fx.run.ctx.gravity, dt = fx.run.ctx.dt, T = fx.run.ctx.period;
  const double tol = 1e-9 * Mg;

  // Phase profile: 72 bins of 10 steps, each bin wholly inside one window.
  ASSERT_EQ(j["phase_deg"].size(), 72u);
  ASSERT_EQ(j["tangential_N"].size(), 72u);
  EXPECT_DOUBLE_EQ(j["phase_deg"][0].get<double>(), 2.5);
  for (int b = 0; b < 72; ++b) {
    const double expect = b < 8 ? -0.1 : b < 50 ? 0.02 : b < 52 ? -0.5 : -0.1;
    EXPECT_NEAR(j["tangential_N"][b].get<double>(), expect * Mg, tol) << "bin " << b;
    EXPECT_NEAR(j["normal_N"][b].get<double>(), 4 * std::abs(expect) * Mg / fx.run.ctx.mu_pw, 1e-6 * Mg) << b;
  }
  // Impulses per cycle: rest 280 steps at -0.1, impact 20 at -0.5, flight 420 at +0.02 (units of M g dt).
  EXPECT_NEAR(j["impulse_down_Ns"].get<double>(), 38 * Mg * dt, 1e-9 * Mg * dt);
  EXPECT_NEAR(j["impulse_up_Ns"].get<double>(), 8.4 * Mg * dt, 1e-9 * Mg * dt);
  EXPECT_NEAR(j["down_up_ratio"].get<double>(), 38 / 8.4, 1e-9);
  EXPECT_NEAR(j["net_tangential_N"].get<double>(), (8.4 - 38) * Mg * dt / T, tol);
  EXPECT_NEAR(j["net_over_Mg"].get<double>(), -29.6 / 720, 1e-9);
  EXPECT_NEAR(j["net_left_N"].get<double>(), 0.6 * j["net_tangential_N"].get<double>(), tol);
  EXPECT_NEAR(j["net_right_N"].get<double>(), 0.4 * j["net_tangential_N"].get<double>(), tol);
  // Window split, detected from floor contact and the bed's momentum.
  EXPECT_NEAR(j["net_by_window"]["flight"].get<double>(), 8.4 / 720 * Mg, tol);
  EXPECT_NEAR(j["net_by_window"]["impact"].get<double>(), -10.0 / 720 * Mg, tol);
  EXPECT_NEAR(j["net_by_window"]["rest"].get<double>(), -28.0 / 720 * Mg, tol);
  EXPECT_NEAR(j["window_deg"]["flight"].get<double>(), 210, 1e-9);
  EXPECT_NEAR(j["window_deg"]["impact"].get<double>(), 10, 1e-9);
  EXPECT_NEAR(j["window_deg"]["rest"].get<double>(), 140, 1e-9);
  const double sum = j["net_by_window"]["flight"].get<double>() + j["net_by_window"]["impact"].get<double>() +
                     j["net_by_window"]["rest"].get<double>();
  EXPECT_NEAR(sum, j["net_tangential_N"].get<double>(), tol);
  // Peaks of the bin-mean profile, as magnitudes.
  EXPECT_NEAR(j["peak_down_N"].get<double>(), 0.5 * Mg, tol);
  EXPECT_NEAR(j["peak_up_N"].get<double>(), 0.02 * Mg, tol);
  EXPECT_DOUBLE_EQ(j["peak_down_phase_deg"].get<double>(), 252.5);
  // Identical cycles: the intervals collapse onto the values.
  ASSERT_TRUE(j["net_ci95"].is_array());
  EXPECT_NEAR(j["net_ci95"][0].get<double>(), j["net_tangential_N"].get<double>(), tol);
  EXPECT_NEAR(j["net_ci95"][1].get<double>(), j["net_tangential_N"].get<double>(), tol);
  for (const char* k : {"impulse_down_Ns", "impulse_up_Ns", "down_up_ratio", "net_tangential_N"})
    EXPECT_TRUE(j["ci95"][k].is_array()) << k;
  EXPECT_EQ(j["bed_motion"]["landings"].get<long>(), 20);
  EXPECT_EQ(j["bed_motion"]["impacts_capped_at_90deg"].get<long>(), 0);
  EXPECT_LT(j["bed_motion"]["max_anchor_residual_over_MgT"].get<double>(), 1e-9);
  EXPECT_EQ(obs.status(), "ok");
  ASSERT_EQ(obs.files().size(), 1u);
  EXPECT_EQ(obs.files()[0].first, "wall_shear.csv");
}

TEST(ObserveWallShear, ImpactWindowEndsWhenTheBedMovesWithTheContainer) {
  // 37 impact steps (18.5 degrees): the window is found from the momentum, not from bin edges.
  Fixture fx(37);
  WallShear obs;
  fx.run.drive({&obs});
  const nlohmann::json j = obs.finish();
  const double Mg = fx.run.ctx.bed_mass * fx.run.ctx.gravity;
  EXPECT_NEAR(j["window_deg"]["impact"].get<double>(), 18.5, 1e-9);
  EXPECT_NEAR(j["window_deg"]["rest"].get<double>(), 360 - 210 - 18.5, 1e-9);
  EXPECT_NEAR(j["net_by_window"]["impact"].get<double>(), -0.5 * 37 / 720 * Mg, 1e-9 * Mg);
}

TEST(ObserveWallShear, NoisyCyclesGiveAnIntervalAroundTheTrueNet) {
  // Cycle-to-cycle noise on the rest-window force: the 95 % interval of the net covers the truth.
  Fixture fx;
  const double Mg = fx.run.ctx.bed_mass * fx.run.ctx.gravity;
  std::vector<double> noise(40);
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0, 0.02);
  for (double& v : noise) v = n(rng);
  fx.run.ctx.measure_cycles = 40;
  fx.run.loads = [&](long c, long k, WallLoads& l) {
    fx.bed.loads(k, l, fx.run.ctx.mu_pw);
    if (fx.bed.window(k) == test::BedCycle::Rest) l[Wall::Left].fy += noise[c] * Mg, l[Wall::Floor].fy -= noise[c] * Mg;
  };
  WallShear obs;
  fx.run.drive({&obs});
  const nlohmann::json j = obs.finish();
  const double truth = -29.6 / 720 * Mg;
  EXPECT_LT(j["net_ci95"][0].get<double>(), truth);
  EXPECT_GT(j["net_ci95"][1].get<double>(), truth);
  EXPECT_GT(j["net_ci95"][1].get<double>() - j["net_ci95"][0].get<double>(), 1e-4 * Mg);
}

TEST(ObserveWallShear, StaticSceneIsNotApplicable) {
  RunContext ctx;
  WallShear obs;
  obs.begin(ctx);
  EXPECT_FALSE(obs.finish()["applicable"].get<bool>());
  EXPECT_TRUE(obs.files().empty());
}

}  // namespace
}  // namespace shaker
