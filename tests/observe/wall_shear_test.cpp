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
  // Window split, detected from floor contact and the floor force. The floor's excess is a plateau
  // through the 20 impact steps; its 4-step (2-degree) trailing mean falls to 10 % of the plateau
  // 3 steps after the plateau ends, so the impact window holds 23 steps.
  EXPECT_NEAR(j["net_by_window"]["flight"].get<double>(), 8.4 / 720 * Mg, tol);
  EXPECT_NEAR(j["net_by_window"]["impact"].get<double>(), -10.3 / 720 * Mg, tol);
  EXPECT_NEAR(j["net_by_window"]["rest"].get<double>(), -27.7 / 720 * Mg, tol);
  EXPECT_NEAR(j["window_deg"]["flight"].get<double>(), 210, 1e-9);
  EXPECT_NEAR(j["window_deg"]["impact"].get<double>(), 11.5, 1e-9);
  EXPECT_NEAR(j["window_deg"]["rest"].get<double>(), 138.5, 1e-9);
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

TEST(ObserveWallShear, ImpactWindowEndsOnceTheFloorTransientHasDecayed) {
  // 37 impact steps: the window is found from the floor force, not from bin edges (37 + 3 steps of
  // the trailing mean's lag = 20 degrees).
  Fixture fx(37);
  WallShear obs;
  fx.run.drive({&obs});
  const nlohmann::json j = obs.finish();
  const double Mg = fx.run.ctx.bed_mass * fx.run.ctx.gravity;
  EXPECT_NEAR(j["window_deg"]["impact"].get<double>(), 20, 1e-9);
  EXPECT_NEAR(j["window_deg"]["rest"].get<double>(), 360 - 210 - 20, 1e-9);
  EXPECT_NEAR(j["net_by_window"]["impact"].get<double>(), (-0.5 * 37 - 0.1 * 3) / 720 * Mg, 1e-9 * Mg);
}

TEST(ObserveWallShear, EdgeShiftsMoveTheSplitByTheForceNextToEachEdge) {
  // 5 degrees = 10 steps. Moving the landing earlier turns 10 flight steps (+0.02 M g) into impact;
  // later, 10 impact steps (-0.5 M g) into flight; the impact's end earlier, 10 impact steps into
  // rest; later, 10 rest steps (-0.1 M g) into impact.
  Fixture fx;
  WallShear obs;
  fx.run.drive({&obs});
  const nlohmann::json j = obs.finish();
  const double Mg = fx.run.ctx.bed_mass * fx.run.ctx.gravity, u = Mg / 720, tol = 1e-9 * Mg;
  const auto& sh = j["net_by_window_edge_shift"];
  // (The base impact holds 23 steps: 20 at -0.5 M g and 3 at -0.1 M g.)
  EXPECT_NEAR(sh["landing_minus_5deg"]["impact"].get<double>(), (-10.3 + 0.2) * u, tol);
  EXPECT_NEAR(sh["landing_minus_5deg"]["flight"].get<double>(), (8.4 - 0.2) * u, tol);
  EXPECT_NEAR(sh["landing_plus_5deg"]["flight"].get<double>(), (8.4 - 5.0) * u, tol);
  EXPECT_NEAR(sh["impact_end_minus_5deg"]["rest"].get<double>(), (-27.7 - 3.8) * u, tol);
  EXPECT_NEAR(sh["impact_end_plus_5deg"]["impact"].get<double>(), (-10.3 - 1.0) * u, tol);
  EXPECT_NEAR(j["edge_shift"]["max_change_N"]["impact"].get<double>(), 5.0 * u, tol);
  // Identical cycles: zero-width intervals, so any shift that moves force is outside them.
  EXPECT_FALSE(j["edge_shift"]["within_ci95"]["impact"].get<bool>());
  // Fixed phase windows: bins 50 and 51 are impact; bin 52 (3 impact steps, 7 rest) is rest.
  EXPECT_NEAR(j["net_by_fixed_window"]["flight"].get<double>(), 8.4 * u, tol);
  EXPECT_NEAR(j["net_by_fixed_window"]["impact"].get<double>(), -10.0 * u, tol);
  EXPECT_NEAR(j["net_by_fixed_window"]["rest"].get<double>(), -28.0 * u, tol);
  EXPECT_DOUBLE_EQ(j["fixed_window_deg"]["impact"].get<double>(), 10);
  // A one-bin move of the flight/impact boundary shifts one bin of impact force (-0.5 x 10 steps).
  EXPECT_NEAR(j["fixed_window_edge_shift"]["max_change_N"]["flight"].get<double>(), 5.0 * u, tol);
}

TEST(ObserveWallShear, ImpactWindowHoldsAFloorForcePulseThatOutlastsTheMomentumExchange) {
  // After the landing (step 501) the floor force is the quasi-static load plus a Gaussian pulse
  // (peak 20 M g at step 510, width 6 steps), and the side walls take a drag pulse of the same
  // shape. The impact must hold the pulse: it ends where the 2-degree trailing mean of the excess
  // has fallen to 10 % of its peak.
  test::SyntheticRun run;
  run.ctx = test::table1_context(720, 4);
  const double Mg = run.ctx.bed_mass * run.ctx.gravity, M = run.ctx.bed_mass;
  auto pulse = [](long k) { return k > 500 ? std::exp(-std::pow((k - 510) / 6.0, 2)) : 0.0; };
  run.loads = [&](long c, long k, WallLoads& l) {
    const bool flight = k > 80 && k <= 500;
    const double ac = (run.container(c, k).vy - run.container(c, k - 1).vy) / run.ctx.dt;
    l[Wall::Floor].contacts = flight ? 0 : 50;
    l[Wall::Floor].fy = flight ? 0 : M * (run.ctx.gravity + ac) + 20 * Mg * pulse(k);
    l[Wall::Left].fy = -0.5 * Mg * pulse(k);
    l[Wall::Left].fx = 2 * Mg;
  };
  WallShear obs;
  run.drive({&obs});
  const nlohmann::json j = obs.finish();
  double total = 0, inside = 0;
  for (long k = 501; k <= 720; ++k) total += pulse(k);
  const double impact_deg = j["window_deg"]["impact"].get<double>();
  for (long k = 501; k < 501 + std::lround(impact_deg * 2); ++k) inside += pulse(k);
  EXPECT_GT(inside / total, 0.95);
  EXPECT_LT(impact_deg, 20);  // and it ends once the pulse has passed
  EXPECT_NEAR(j["net_by_window"]["impact"].get<double>() / j["net_tangential_N"].get<double>(), inside / total, 1e-6);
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
