// Every contact model is calibrated to the paper model's mean-pair restitution and contact time at
// the reference impact speed a*omega, so that a model effect is not a stiffness effect. Checked on
// the resolved parameters and, independently, by a DEM impact through the native backend.

#include <cmath>

#include <gtest/gtest.h>

#include "contact/contact_law.h"
#include "native_backend/native_backend.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"
#include "support/test_support.h"

namespace shaker {
namespace {

nlohmann::json baseline() { return test::read_json(test::source_dir() / "experiments/baseline.json"); }

/// Head-on impact of two mean particles at v through the native backend (fine step).
std::pair<double, double> dem_pair_impact(const std::string& model, double v) {
  auto spec = test::two_particle_collision(1e-3, 1e-3, v, 0.2 * v * 1e-7);
  spec["contact_model"] = model;
  spec["vibration"] = baseline()["vibration"];  // sets the calibration speed a*omega
  spec["run"] = {{"duration", 1e-3}};
  spec["time_step"] = {{"fraction_of_contact_time", 0.005}};
  spec["materials"]["particle_particle"]["mu"] = 0.0;
  auto b = create_native_backend(parse_scene(spec), 1);
  ParticleState st;
  double t_on = -1, t_off = -1;
  for (int k = 0; k < 200000 && t_off < 0; ++k) {
    b->step();
    b->read_state(st);
    bool touching = std::abs(st.x[1] - st.x[0]) < 1e-3;
    if (touching && t_on < 0) t_on = b->time();
    if (!touching && t_on >= 0) t_off = b->time();
  }
  return {(st.vx[1] - st.vx[0]) / v, t_off - t_on};
}

TEST(ContactCalibration, EveryModelMatchesMeanPairRestitutionAndContactTime) {
  for (const std::string& name : contact_model_names()) {
    auto spec = baseline();
    spec["contact_model"] = name;
    ResolvedContact law = resolve_contact(parse_scene(spec));
    EXPECT_NEAR(law.pp_mean.e, 0.800, 0.001) << name;
    EXPECT_NEAR(law.pp_mean.t_c / 3.5036e-5, 1.0, 0.005) << name;
    EXPECT_NEAR(law.pw_mean.e, 0.800, 0.001) << name;
    EXPECT_NEAR(law.pw_mean.t_c / 3.503e-5, 1.0, 0.005) << name;
    EXPECT_NEAR(law.v_ref, 0.12566, 1e-4);
  }
}

TEST(ContactCalibration, ASecondResolveOfTheSameSceneIntegratesNoImpactAndGivesTheSameLaw) {
  // `shaker run` resolves a scene's law several times (spec check, backend, observers); a Hertz
  // calibration integrates ~10^2 impacts, so the figures are remembered per input.
  auto spec = baseline();
  spec["contact_model"] = "hertz_mindlin";
  spec["materials"]["particle_particle"]["k_n"] = 5289 * 1.25;  // a law no other test resolves
  const Scene scene = parse_scene(spec);
  const long before = normal_impact_integrations();
  const ResolvedContact first = resolve_contact(scene);
  const long integrated = normal_impact_integrations() - before;
  EXPECT_GT(integrated, 10) << "a Hertz calibration integrates many impacts";
  const ResolvedContact second = resolve_contact(scene);
  EXPECT_EQ(normal_impact_integrations() - before, integrated) << "the second resolve integrates none";
  EXPECT_EQ(second.pp.k_n, first.pp.k_n);
  EXPECT_EQ(second.pp.nu_n, first.pp.nu_n);
  EXPECT_EQ(second.pw.k_n, first.pw.k_n);
  EXPECT_EQ(second.pp_mean.e, first.pp_mean.e);
  EXPECT_EQ(second.pp_large.t_c, first.pp_large.t_c);
  // A different input is integrated, not served from the memo.
  spec["materials"]["particle_particle"]["k_n"] = 5289 * 1.5;
  const ResolvedContact other = resolve_contact(parse_scene(spec));
  EXPECT_GT(normal_impact_integrations() - before, integrated);
  EXPECT_NE(other.pp.k_n, first.pp.k_n);
}

TEST(ContactCalibration, HertzModelReproducesItsCalibrationInADemImpact) {
  auto [e, tc] = dem_pair_impact("hertz_mindlin", 0.12566);
  EXPECT_NEAR(e, 0.800, 0.005);
  EXPECT_NEAR(tc / 3.5036e-5, 1.0, 0.01);
  // Hertz: the contact is shorter at higher speed (t_c ~ v^-1/5), the linear model's is not.
  auto [e2, tc2] = dem_pair_impact("hertz_mindlin", 4 * 0.12566);
  EXPECT_NEAR(tc2 / tc, std::pow(4.0, -0.2), 0.02);
  auto [e3, tc3] = dem_pair_impact("paper_linear", 4 * 0.12566);
  EXPECT_NEAR(tc3 / 3.5036e-5, 1.0, 0.01);
  (void)e2, (void)e3;
}

}  // namespace
}  // namespace shaker
