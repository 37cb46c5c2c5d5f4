// Bad input fails before anything runs: exit status 2, a message naming the JSON path, nothing written.

#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;

json baseline() { return test::read_json(test::source_dir() / "experiments/baseline.json"); }

struct BadSpec {
  std::string name;
  std::function<void(json&)> mutate;
  std::string path;  ///< must appear in the message
};

std::vector<BadSpec> bad_specs() {
  return {
      {"UnknownTopLevelKey", [](json& j) { j["partciles"] = 1; }, "/partciles"},
      {"UnknownNestedKey", [](json& j) { j["particles"]["densty"] = 2500; }, "/particles/densty"},
      {"NegativeDensity", [](json& j) { j["particles"]["density"] = -1; }, "/particles/density"},
      {"DensityAsString", [](json& j) { j["particles"]["density"] = "heavy"; }, "/particles/density"},
      {"ZeroCount", [](json& j) { j["particles"]["count"] = 0; }, "/particles/count"},
      {"FractionalCount", [](json& j) { j["particles"]["count"] = 10.5; }, "/particles/count"},
      {"MinAboveMaxDiameter", [](json& j) { j["particles"]["diameter"] = {{"min", 2e-3}, {"max", 1e-3}}; }, "/particles/diameter/min"},
      {"NegativeDiameter", [](json& j) { j["particles"]["diameter"]["min"] = -1e-3; }, "/particles/diameter/min"},
      {"MissingDiameterMax", [](json& j) { j["particles"]["diameter"].erase("max"); }, "/particles/diameter/max"},
      {"CountAndDepthBoth", [](json& j) { j["particles"]["bed_depth_over_d"] = 20; }, "/particles/bed_depth_over_d"},
      {"UnknownInertia", [](json& j) { j["particles"]["inertia"] = "hollow"; }, "/particles/inertia"},
      {"UnknownThreadSplit", [](json& j) { j["native"]["thread_split"] = "dynamic"; }, "/native/thread_split"},
      {"RestitutionAboveOne", [](json& j) { auto& m = j["materials"]["particle_particle"]; m.erase("nu_n"); m["restitution"] = 1.2; }, "/materials/particle_particle/restitution"},
      {"RestitutionZero", [](json& j) { auto& m = j["materials"]["particle_wall"]; m.erase("nu_n"); m["restitution"] = 0; }, "/materials/particle_wall/restitution"},
      {"NegativeFriction", [](json& j) { j["materials"]["particle_wall"]["mu"] = -0.1; }, "/materials/particle_wall/mu"},
      {"ZeroStiffness", [](json& j) { j["materials"]["particle_particle"]["k_n"] = 0; }, "/materials/particle_particle/k_n"},
      {"NegativeDashpot", [](json& j) { j["materials"]["particle_particle"]["nu_n"] = -1; }, "/materials/particle_particle/nu_n"},
      {"DashpotAndRestitution", [](json& j) { j["materials"]["particle_particle"]["restitution"] = 0.8; }, "/materials/particle_particle/restitution"},
      {"MissingParticleParticle", [](json& j) { j["materials"].erase("particle_particle"); }, "/materials/particle_particle"},
      {"MissingMaterials", [](json& j) { j.erase("materials"); }, "/materials"},
      {"UnknownMaterialKey", [](json& j) { j["materials"]["particle_wall"]["k_normal"] = 1; }, "/materials/particle_wall/k_normal"},
      {"AmplitudeWithZeroFrequency", [](json& j) { j["vibration"]["frequency"] = 0; }, "/vibration/amplitude_over_d"},
      {"NegativeFrequency", [](json& j) { j["vibration"]["frequency"] = -20; }, "/vibration/frequency"},
      {"AmplitudeAndGamma", [](json& j) { j["vibration"]["gamma"] = 1.6; }, "/vibration/gamma"},
      {"ContainerNarrowerThanParticle", [](json& j) { j["container"] = {{"width", 0.5e-3}}; }, "/container/width"},
      {"NegativeWidth", [](json& j) { j["container"]["width_over_d"] = -5; }, "/container/width_over_d"},
      {"UnknownWall", [](json& j) { j["container"]["walls"] = {"floor", "ceiling"}; }, "/container/walls/1"},
      {"GeneratedBedWithoutFloor", [](json& j) { j["container"]["walls"] = {"left", "right"}; }, "/container/walls"},
      {"NegativeDt", [](json& j) { j["time_step"]["dt"] = -1e-6; }, "/time_step/dt"},
      {"DtAboveStableBound", [](json& j) { j["time_step"]["dt"] = 2e-5; }, "/time_step/dt"},
      {"DtAndFraction", [](json& j) { j["time_step"]["fraction_of_contact_time"] = 0.1; }, "/time_step/fraction_of_contact_time"},
      {"NegativeCycles", [](json& j) { j["run"]["measure_cycles"] = -5; }, "/run/measure_cycles"},
      {"SettleMinAboveMax", [](json& j) { j["run"]["settle"] = {{"min_time", 2.0}, {"max_time", 1.0}}; }, "/run/settle/min_time"},
      {"UnknownObservable", [](json& j) { j["observables"] = {"wall_sheer"}; }, "/observables/0"},
      {"UnknownContactModel", [](json& j) { j["contact_model"] = "hertz_mindlim"; }, "/contact_model"},
      {"UnknownBackend", [](json& j) { j["backend"] = "bullet"; }, "/backend"},
      {"NegativeGravity", [](json& j) { j["gravity"] = -9.81; }, "/gravity"},
      {"UnknownNativeKey", [](json& j) { j["native"] = {{"skin", 0.1}}; }, "/native/skin"},
      {"Box2DStepsTooFew", [](json& j) { j["box2d"] = {{"steps_per_cycle", 2}}; }, "/box2d/steps_per_cycle"},
      {"ParticleListOutsideContainer", [](json& j) { j["particles"] = {{"list", {{{"x", -1.0}, {"y", 0.01}, {"d", 1e-3}}}}}; }, "/particles/list/0/x"},
      {"DtGivingTooManyStepsPerCycle", [](json& j) { j["time_step"]["dt"] = 1e-300; }, "/time_step/dt"},
      {"OverdampedPairWithFractionOfContactTime", [](json& j) { j["time_step"] = {{"fraction_of_contact_time", 0.1}}; j["materials"]["particle_particle"]["nu_n"] = 5; }, "/materials/particle_particle/nu_n"},
      {"ContainerWiderThanTheParticleLimit", [](json& j) { j["container"]["width_over_d"] = 3e9; }, "/container/width_over_d"},
      {"BedDepthGivingTooManyParticles", [](json& j) { j["particles"].erase("count"); j["particles"]["bed_depth_over_d"] = 1e5; j["container"]["width_over_d"] = 1e6; }, "/particles/bed_depth_over_d"},
      {"SettleCheckIntervalBeyondAStepCount", [](json& j) { j["run"]["settle"]["check_interval"] = 1e300; }, "/run/settle/check_interval"},
      {"SettleMaxTimeBeyondAStepCount", [](json& j) { j["run"]["settle"]["max_time"] = 1e300; }, "/run/settle/max_time"},
      {"BedTallerThanItsWalls", [](json& j) { j["particles"]["count"] = 20000; j["container"]["wall_height_over_d"] = 100; }, "/particles/count"},
      {"WallTiltOutOfRange", [](json& j) { j["container"]["wall_tilt_deg"] = 80; }, "/container/wall_tilt_deg"},
      {"WallsLeaningInwardMeetBelowTheirTop", [](json& j) { j["container"]["wall_tilt_deg"] = -60; }, "/container/wall_tilt_deg"},
      {"FrictionPhaseWindowOutOfRange", [](json& j) { j["materials"]["particle_wall"]["side_friction_phase_deg"] = {{0, 400}}; }, "/materials/particle_wall/side_friction_phase_deg/0/1"},
      {"UnknownCoulombCap", [](json& j) { j["native"]["coulomb_cap"] = "abs"; }, "/native/coulomb_cap"},
      {"StaticSceneWithoutDurationOrSettle", [](json& j) { j.erase("vibration"); j["run"] = {{"settle", false}}; }, "/run/duration"},
  };
}

class BadSpecTest : public ::testing::TestWithParam<BadSpec> {};

TEST_P(BadSpecTest, FailsWithExitTwoNamingTheFieldAndWritesNothing) {
  test::TempDir dir;
  json spec = baseline();
  GetParam().mutate(spec);
  test::write_json(dir / "spec.json", spec);
  auto r = test::run_shaker("run '" + (dir / "spec.json").string() + "' --quiet --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().path), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "result.json"));
}

INSTANTIATE_TEST_SUITE_P(SceneSpec, BadSpecTest, ::testing::ValuesIn(bad_specs()),
                         [](const auto& info) { return info.param.name; });

TEST(SceneSpecMessages, UnknownKeySuggestsTheClosestKnownKey) {
  test::TempDir dir;
  json spec = baseline();
  spec["particles"]["densty"] = 2500;
  test::write_json(dir / "spec.json", spec);
  auto r = test::run_shaker("validate '" + (dir / "spec.json").string() + "'");
  EXPECT_NE(r.output.find("shaker: error: /particles/densty: unknown key; did you mean \"density\"?"), std::string::npos)
      << r.output;
}

TEST(SceneSpecMessages, OutOfRangeNamesTheAllowedRange) {
  test::TempDir dir;
  json spec = baseline();
  spec["materials"]["particle_wall"]["mu"] = -0.1;
  test::write_json(dir / "spec.json", spec);
  auto r = test::run_shaker("validate '" + (dir / "spec.json").string() + "'");
  EXPECT_NE(r.output.find("shaker: error: /materials/particle_wall/mu: must be in [0, 1000], got -0.1"), std::string::npos)
      << r.output;
}

TEST(SceneSpecMessages, UnstableTimeStepGivesBothNumbers) {
  test::TempDir dir;
  json spec = baseline();
  spec["time_step"]["dt"] = 2e-5;
  test::write_json(dir / "spec.json", spec);
  auto r = test::run_shaker("run '" + (dir / "spec.json").string() + "' --out '" + (dir / "o").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("dt = 2e-05 s exceeds the stable bound 4.5146e-06 s of the stiffest mode (hexagonal packing (d_min))"),
            std::string::npos)
      << r.output;
}

TEST(SceneSpecMessages, TinyDtNamesTheStepsPerCycleLimitAndTheSmallestDt) {
  auto r = test::run_shaker("validate '" + (test::source_dir() / "experiments/baseline.json").string() +
                            "' --set time_step.dt=1e-300");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("shaker: error: /time_step/dt: gives 5e+298 steps per cycle (dt = 1e-300 s); at most 1e+09, so dt "
                          "must be >= 5e-11 s"),
            std::string::npos)
      << r.output;
}

TEST(SceneSpecMessages, TinyBox2DStaticStepNamesItsStepCountLimit) {
  test::TempDir dir;
  auto r = test::run_shaker("run '" + (test::source_dir() / "experiments/baseline.json").string() +
                            "' --backend box2d --set vibration.amplitude_over_d=0 --set run.duration=1 --set box2d.static_dt=1e-300"
                            " --allow-unstable --quiet --out '" + (dir / "o").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("shaker: error: /box2d/static_dt: gives 1e+300 steps"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}

TEST(SceneSpecMessages, OverdampedPairNamesTheDashpotAndTheCriticalDamping) {
  test::TempDir dir;
  auto r = test::run_shaker("run '" + (test::source_dir() / "experiments/baseline.json").string() +
                            "' --set time_step.fraction_of_contact_time=0.1 --set materials.particle_particle.nu_n=5 --out '" +
                            (dir / "o").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("shaker: error: /materials/particle_particle/nu_n: must be < 0.1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("critical damping"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}

TEST(SceneSpecMessages, AbsurdlyWideContainerNamesTheWidthLimit) {
  auto r = test::run_shaker("validate '" + (test::source_dir() / "experiments/baseline.json").string() +
                            "' --set container.width_over_d=3e9");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/container/width_over_d: the container is 3e+09 particle diameters wide; at most 1e+07"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("too narrow"), std::string::npos) << r.output;
}

TEST(SceneSpecMessages, MalformedJsonGivesLineAndColumn) {
  test::TempDir dir;
  std::ofstream(dir / "bad.json") << "{\n  \"particles\": {\n    \"count\": 10,,\n  }\n}\n";
  auto r = test::run_shaker("validate '" + (dir / "bad.json").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("malformed JSON at line 3"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace shaker
