// Bed height, centre of mass, kinetic energy against phase; take-off and landing phases.

#include <gtest/gtest.h>

#include "observe/bed_state.h"
#include "observe/synthetic_bed.h"

namespace shaker {
namespace {

constexpr double d = 1e-3;

TEST(ObserveBedState, PrescribedRigidFlightGivesProfilesAndPhases) {
  test::SyntheticRun run;
  run.ctx = test::table1_context(720, 8);
  test::BedCycle bed;  // floor contact lost for steps 81..500
  bed.build(run);
  run.loads = [&](long, long k, WallLoads& l) { bed.loads(k, l, run.ctx.mu_pw); };
  // A 50 x 10 lattice that lifts off the floor by z = 0.5 d sin(pi (k - 80) / 420) during the flight.
  const double dt = run.ctx.dt, zmax = 0.5 * d, m = 1e-6;
  auto z = [&](long k) { return k > 80 && k <= 500 ? zmax * std::sin(std::numbers::pi * (k - 80) / 420.0) : 0.0; };
  auto zdot = [&](long k) {
    return k > 80 && k <= 500 ? zmax * std::numbers::pi / (420 * dt) * std::cos(std::numbers::pi * (k - 80) / 420.0)
                              : 0.0;
  };
  run.state = [&](long c, long k, ParticleState& s) {
    const ContainerState cs = run.container(c, k);
    s.resize(500);
    for (int i = 0; i < 500; ++i) {
      s.x[i] = (i % 50 + 0.5) * d, s.y[i] = cs.y + (i / 50 + 0.5) * d + z(k);
      s.vx[i] = 0, s.vy[i] = cs.vy + zdot(k), s.omega[i] = 0, s.d[i] = d, s.m[i] = m;
    }
  };
  BedState obs;
  run.drive({&obs});
  const nlohmann::json j = obs.finish();
  const nlohmann::json& p = j["profile"];
  ASSERT_EQ(j["phase_deg"].size(), 72u);
  for (int f = 0; f < 72; ++f) {
    const long k = 10 * f;
    EXPECT_NEAR(j["phase_deg"][f].get<double>(), 5.0 * f, 1e-9);
    // 95th percentile (nearest rank) of the tops (1..10 d, 50 each) is 10 d.
    EXPECT_NEAR(p["height_m"][f].get<double>(), 10 * d + z(k), 1e-12) << f;
    EXPECT_NEAR(p["com_m"][f].get<double>(), 5 * d + z(k), 1e-12) << f;
    EXPECT_NEAR(p["com_vy_rel_m_s"][f].get<double>(), zdot(k), 1e-9) << f;
    EXPECT_NEAR(p["ke_rel_J"][f].get<double>(), 0.5 * 500 * m * zdot(k) * zdot(k), 1e-15) << f;
  }
  EXPECT_NEAR(j["height_phase0_over_d"].get<double>(), 10, 1e-9);
  // Floor contact is lost in step 81 and returns in step 501 (mid-step phases).
  EXPECT_NEAR(j["takeoff_phase_deg"].get<double>(), 40.25, 1e-9);
  EXPECT_NEAR(j["landing_phase_deg"].get<double>(), 250.25, 1e-9);
  EXPECT_NEAR(j["flight_deg"].get<double>(), 210, 1e-9);
  EXPECT_NEAR(j["cycles_with_flight_fraction"].get<double>(), 1, 1e-12);
  EXPECT_NEAR(j["floor_contact_fraction"][10].get<double>(), 0, 1e-12);
  EXPECT_NEAR(j["floor_contact_fraction"][60].get<double>(), 1, 1e-12);
  for (const char* key : {"height_mean_m", "com_mean_m", "ke_mean_J", "takeoff_phase_deg", "landing_phase_deg"})
    EXPECT_TRUE(j["ci95"][key].is_array()) << key;
}

TEST(ObserveBedState, TakeOffPhasesAcrossZeroDegreesAverageOnTheCircle) {
  // Flights starting at 355 and 5 degrees in alternate cycles average to 0, not 180.
  test::SyntheticRun run;
  run.ctx = test::table1_context(720, 10);
  run.loads = [](long c, long k, WallLoads& l) {
    const long start = c % 2 == 0 ? 710 : 10;  // step k covers phase ((k - 1) / 2, k / 2] degrees
    const bool flight = c % 2 == 0 ? (k > start) : (k > start && k <= start + 200);
    l[Wall::Floor].contacts = flight ? 0 : 5;
  };
  BedState obs(4);
  run.drive({&obs});
  const nlohmann::json j = obs.finish();
  const double t = j["takeoff_phase_deg"].get<double>();
  EXPECT_TRUE(t < 1 || t > 359) << t;
}

TEST(ObserveBedState, StaticSceneIsNotApplicable) {
  RunContext ctx;
  BedState obs;
  obs.begin(ctx);
  EXPECT_FALSE(obs.finish()["applicable"].get<bool>());
}

}  // namespace
}  // namespace shaker
