// What the backend reports about itself (Backend::active(), describe_box2d) and the interface basics:
// spawn order, SI state, time step rules, scenes without a container.

#include <cmath>
#include <iostream>
#include <numbers>

#include <gtest/gtest.h>

#include "box2d_scenes.h"
#include "scene/packing.h"

namespace shaker::test::b2d {
namespace {

TEST(Box2DReport, ActiveNamesTheModelUnitsAndSettings) {
  json spec = bed(50, 10, 0.8, 1.0, 1.0);
  spec["vibration"] = {{"frequency", 20}, {"gamma", 1.61}};
  auto b = make_backend(spec);
  json a = b->active();
  EXPECT_EQ(a["contact_model"], "box2d_rigid_impulse");
  EXPECT_EQ(a["contact_model_description"], "rigid, impulse-based, Coulomb friction, restitution with threshold");
  EXPECT_EQ(a["contact_listener"]["registered"], false);  // Table-1 materials mix exactly
  EXPECT_EQ(a["units"]["length_unit_m"], 1e-3);
  EXPECT_EQ(a["time_step"]["steps_per_cycle"], 2000);
  EXPECT_DOUBLE_EQ(a["time_step"]["dt_s"].get<double>(), 1.0 / 20 / 2000);
  EXPECT_EQ(a["iterations"]["velocity"], 8);
  EXPECT_EQ(a["iterations"]["position"], 3);
  const double gh = kG * a["time_step"]["dt_float_s"].get<double>();
  EXPECT_NEAR(a["restitution_threshold"]["micro_bounce_bound_m_s"].get<double>(), gh / (1 - 0.8), 1e-9);
  EXPECT_NEAR(a["restitution_threshold"]["value_m_s"].get<double>(), 1.5 * gh / (1 - 0.8), 1e-9);
  EXPECT_EQ(a["restitution_threshold"]["below_bound"], false);
  EXPECT_NEAR(a["compile_time_constants_si"]["linear_slop_m"].get<double>(), 5e-6, 1e-12);
  EXPECT_TRUE(a["ignored_fields"].is_object());
  EXPECT_EQ(b->name(), "box2d");
  b->record_wall_loads(true);
  EXPECT_EQ(b->active()["contact_listener"]["registered"], true);
  b->record_wall_loads(false);
  EXPECT_EQ(b->active()["contact_listener"]["registered"], false);
  std::cout << "[measured] describe: " << describe_box2d(parse_scene(spec)).dump().size() << " bytes of JSON\n";
}

TEST(Box2DReport, RestitutionFromDashpotIsThePaperMeanPairValue) {
  json spec = bed(50, 10, 0.8, 1.0, 1.0);
  spec["materials"]["particle_particle"] = {{"k_n", 5289}, {"nu_n", 8.337e-3}, {"mu", 1}};
  spec["materials"]["particle_wall"] = {{"k_n", 10580}, {"nu_n", 1.667e-2}, {"mu", 1}};
  json d = describe_box2d(parse_scene(spec));
  // Table 1's dashpots are the ones for e = 0.8 on the mean pair.
  EXPECT_NEAR(d["materials"]["particle_particle"]["restitution"].get<double>(), 0.8, 2e-3);
  EXPECT_NEAR(d["materials"]["particle_wall"]["restitution"].get<double>(), 0.8, 2e-3);
  EXPECT_NE(d["materials"]["particle_particle"]["restitution_source"].get<std::string>().find("k_n, nu_n"),
            std::string::npos);
}

TEST(Box2DReport, ThresholdRulesAndFallbacks) {
  auto threshold = [](json spec) {
    Scene s = parse_scene(spec);
    s.allow_unstable = true;  // a threshold below the bound is refused otherwise (Box2DThresholdGuard)
    return describe_box2d(s)["restitution_threshold"];
  };
  json spec = one_disc(5 * kD, 5 * kD, 0, 0, 1.0, 0.5, {"floor"});
  json t = threshold(spec);  // e = 1: no finite bound, 2 g dt
  EXPECT_TRUE(t["micro_bounce_bound_m_s"].is_null());
  EXPECT_NEAR(t["value_m_s"].get<double>(), 2 * kG * static_cast<float>(2.5e-5), 1e-9);
  spec["gravity"] = 0;
  EXPECT_EQ(threshold(spec)["value_m_s"], 0.0);  // no gravity, no micro-bounce
  spec["gravity"] = kG;
  spec["box2d"] = {{"restitution_threshold", 1e-4}};  // below g dt with e = 1: resting contacts bounce
  EXPECT_TRUE(threshold(spec).contains("warning"));
  spec = one_disc(5 * kD, 5 * kD, 0, 0, 0.8, 0.5, {"floor"});
  spec["box2d"] = {{"restitution_threshold", 1e-4}};  // the bound is g dt / 0.2 = 1.23 mm/s
  t = threshold(spec);
  EXPECT_EQ(t["value_m_s"], 1e-4);
  EXPECT_EQ(t["source"], "box2d.restitution_threshold");
  EXPECT_EQ(t["below_bound"], true);
  EXPECT_TRUE(t.contains("warning"));
}

TEST(Box2DReport, StateIsSIInSpawnOrder) {
  json spec = bed(30, 10, 0.8, 1.0, 1.0);
  Scene scene = parse_scene(spec);
  auto b = create_box2d_backend(scene, 4);
  EXPECT_EQ(b->active()["threads"]["used"], 1);
  EXPECT_DOUBLE_EQ(b->dt(), 2.5e-5);  // box2d.static_dt: the container does not vibrate
  auto init = initial_particles(scene);
  ParticleState s;
  b->read_state(s);
  ASSERT_EQ(s.size(), init.size());
  for (std::size_t i = 0; i < init.size(); ++i) {
    EXPECT_NEAR(s.x[i], init[i].x, 1e-9);
    EXPECT_NEAR(s.y[i], init[i].y, 1e-9);
    EXPECT_NEAR(s.vx[i], init[i].vx, 1e-9);
    EXPECT_EQ(s.d[i], init[i].d);
    EXPECT_DOUBLE_EQ(s.m[i], kRho * std::numbers::pi / 6 * init[i].d * init[i].d * init[i].d);
  }
  ASSERT_TRUE(run_steps(*b, 400));  // the bottom row lands after ~200 steps
  EXPECT_EQ(b->steps_taken(), 400);
  EXPECT_DOUBLE_EQ(b->time(), 400 * 2.5e-5);
  EXPECT_GT(b->contact_count(), 0);
}

TEST(Box2DReport, TwoDiscCollisionWithoutContainer) {
  // No container, no gravity: a head-on collision conserves momentum and keeps e for the pair.
  json spec = json::parse(R"({
    "particles": {"list": [{"x": 0, "y": 0, "d": 1e-3, "vx": 0.1}, {"x": 2e-3, "y": 0, "d": 1e-3, "vx": -0.05}],
                  "density": 2500},
    "materials": {"particle_particle": {"k_n": 5289, "restitution": 0.9, "mu": 0.5}},
    "gravity": 0, "run": {"duration": 0.02}, "backend": "box2d"})");
  auto b = make_backend(spec);
  ASSERT_TRUE(run_steps(*b, 800));
  ParticleState s;
  b->read_state(s);
  EXPECT_NEAR(s.vx[0] + s.vx[1], 0.05, 1e-7);
  EXPECT_NEAR(s.vx[1] - s.vx[0], 0.9 * 0.15, 1e-6);
  EXPECT_EQ(b->container().y, 0.0);
}

TEST(Box2DReport, InertiaOptionIsUsed) {
  // A spinning disc set down on a frictional floor ends up rolling at v = omega0 r k / (k + 1), with
  // I = k m r^2 (angular momentum about the contact point is conserved): 2/7 omega0 r for the solid
  // sphere (I = m d^2/10), 1/3 omega0 r for the disc (I = m d^2/8) - the SetMassData inertia is used.
  for (auto [inertia, k] : {std::pair{"solid_sphere", 0.4}, std::pair{"disc", 0.5}}) {
    json spec = one_disc(5 * kD, 0.5 * kD + 1e-7, 0, 0, 0.1, 0.5, {"floor"}, 50 * kD);
    spec["particles"]["list"][0]["x"] = 25 * kD;
    spec["particles"]["list"][0]["omega"] = 100.0;
    spec["particles"]["inertia"] = inertia;
    auto b = make_backend(spec);
    ASSERT_TRUE(run_steps(*b, 400));  // slip stops after ~ v / (mu g) = 3 ms = 120 steps
    ParticleState s;
    b->read_state(s);
    const double r = 0.5 * kD, v_roll = -k / (k + 1) * 100.0 * r;
    std::cout << "[measured] " << inertia << ": vx = " << s.vx[0] << " m/s, expected " << v_roll << ", omega r = "
              << s.omega[0] * r << "\n";
    EXPECT_NEAR(s.vx[0], v_roll, 1e-4 * std::abs(v_roll));
    EXPECT_NEAR(s.omega[0] * r, -s.vx[0], 1e-4 * std::abs(v_roll));  // rolling without slip
  }
}

}  // namespace
}  // namespace shaker::test::b2d
