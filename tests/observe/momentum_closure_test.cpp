// Momentum closure and the Coulomb bound of the wall loads.

#include <gtest/gtest.h>

#include "observe/momentum_closure.h"
#include "observe/synthetic_bed.h"

namespace shaker {
namespace {

struct Fixture {
  test::SyntheticRun run;
  test::BedCycle bed;
  Fixture() {
    run.ctx = test::table1_context(720, 12);
    bed.build(run);
    run.loads = [this](long, long k, WallLoads& l) { bed.loads(k, l, run.ctx.mu_pw); };
    run.state = [this](long c, long k, ParticleState& s) { bed.state(run, c, k, s); };
  }
  nlohmann::json drive(MomentumClosure& obs) {
    run.drive({&obs});
    return obs.finish();
  }
};

TEST(ObserveMomentumClosure, BalancedLoadsAreOk) {
  Fixture fx;
  MomentumClosure obs;
  const nlohmann::json j = fx.drive(obs);
  EXPECT_EQ(obs.status(), "ok");
  EXPECT_EQ(j["status"], "ok");
  EXPECT_NEAR(j["ratio"].get<double>(), 1, 1e-9);
  EXPECT_NEAR(j["raw_ratio"].get<double>(), 1, 1e-9);
  EXPECT_TRUE(j["momentum_change_accounted"].get<bool>());
  EXPECT_TRUE(j["ci95"]["ratio"].is_array());
  EXPECT_TRUE(j["coulomb"]["ok"].get<bool>());
  // The synthetic loads have |fy| = mu/4 (|fx_L| + |fx_R|).
  EXPECT_NEAR(j["coulomb"]["max_side_tangential_over_normal"].get<double>(), 0.125, 1e-6);
}

TEST(ObserveMomentumClosure, KnownMomentumImbalanceIsSuspect) {
  // The floor reports 2 % of the bed weight more than moved the bed during every contact step
  // (300 of 720 steps): 0.83 % over the cycle.
  Fixture fx;
  fx.bed.extra_floor = 0.02;
  MomentumClosure obs;
  const nlohmann::json j = fx.drive(obs);
  EXPECT_EQ(obs.status(), "suspect");
  const double contact_fraction = (720.0 - 420) / 720;
  EXPECT_NEAR(j["ratio"].get<double>(), 1 + 0.02 * contact_fraction, 1e-9);
  EXPECT_FALSE(j["reasons"].empty());
}

TEST(ObserveMomentumClosure, SmallImbalanceWithinToleranceIsOk) {
  Fixture fx;
  fx.bed.extra_floor = 0.004 * 720 / 300;  // 0.4 % over the cycle
  MomentumClosure obs;
  const nlohmann::json j = fx.drive(obs);
  EXPECT_NEAR(j["ratio"].get<double>(), 1.004, 1e-9);
  EXPECT_EQ(obs.status(), "ok");
}

TEST(ObserveMomentumClosure, MomentumChangeOfTheBedIsAccountedFor) {
  // The floor pushes 5 % harder than the weight and the bed really accelerates: the plain mean
  // force is 1.05 M g, the closure with the momentum change from the frames is exact.
  test::SyntheticRun run;
  run.ctx = test::table1_context(360, 10);
  const double M = run.ctx.bed_mass, Mg = M * run.ctx.gravity, excess = 0.05 * Mg;
  run.loads = [&](long, long, WallLoads& l) {
    l[Wall::Floor].fy = Mg + excess;
    l[Wall::Floor].contacts = 10;
  };
  run.state = [&](long c, long k, ParticleState& s) {
    s.resize(4);
    for (int i = 0; i < 4; ++i) {
      s.x[i] = (i + 0.5) * 1e-3, s.y[i] = 0.5e-3, s.vx[i] = 0, s.omega[i] = 0, s.d[i] = 1e-3, s.m[i] = M / 4;
      s.vy[i] = excess / M * run.time(c, k);
    }
  };
  MomentumClosure obs;
  run.drive({&obs});
  const nlohmann::json j = obs.finish();
  EXPECT_NEAR(j["raw_ratio"].get<double>(), 1.05, 1e-9);
  EXPECT_NEAR(j["ratio"].get<double>(), 1, 1e-9);
  EXPECT_NEAR(j["momentum_change_over_MgT"].get<double>(), 0.05, 1e-9);
  EXPECT_EQ(obs.status(), "ok");
}

TEST(ObserveMomentumClosure, TangentialBeyondCoulombIsSuspect) {
  Fixture fx;
  fx.run.loads = [&](long, long k, WallLoads& l) {
    fx.bed.loads(k, l, fx.run.ctx.mu_pw);
    // One 5-degree bin (steps 611..620) in which the side walls' normal load is far too small.
    if (k > 610 && k <= 620) l[Wall::Left].fx = 0.1 * std::abs(l[Wall::Left].fy), l[Wall::Right].fx = 0;
  };
  MomentumClosure obs;
  const nlohmann::json j = fx.drive(obs);
  EXPECT_EQ(obs.status(), "suspect");
  EXPECT_FALSE(j["coulomb"]["ok"].get<bool>());
  EXPECT_GT(j["coulomb"]["max_side_tangential_over_normal"].get<double>(), fx.run.ctx.mu_pw);
  EXPECT_NEAR(j["ratio"].get<double>(), 1, 1e-9);  // the momentum still closes
}

TEST(ObserveMomentumClosure, StaticSceneIsNotApplicableAndOk) {
  RunContext ctx;
  MomentumClosure obs;
  obs.begin(ctx);
  const nlohmann::json j = obs.finish();
  EXPECT_FALSE(j["applicable"].get<bool>());
  EXPECT_EQ(obs.status(), "ok");
}

}  // namespace
}  // namespace shaker
