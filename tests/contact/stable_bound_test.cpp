// The stable time-step bound counts a contact's tangential-rotational mode only when the law can
// exert a tangential force: with mu = 0 the Coulomb cap is zero, so a frictional law's bound is
// the frictionless one (the normal mode alone), and with mu > 0 it is stricter.

#include <gtest/gtest.h>

#include "contact/contact_law.h"
#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;

ResolvedContact resolved(const std::string& model, double mu_pp, double mu_pw) {
  json spec = test::read_json(test::source_dir() / "experiments/baseline.json");
  spec["contact_model"] = model;
  spec["materials"]["particle_particle"]["mu"] = mu_pp;
  spec["materials"]["particle_wall"]["mu"] = mu_pw;
  return resolve_contact(parse_scene(spec));
}

TEST(StableBound, WithoutFrictionAFrictionalLawHasTheFrictionlessBound) {
  const double frictionless = resolved("frictionless", 1, 1).dt_stable;
  EXPECT_DOUBLE_EQ(resolved("paper_linear", 0, 0).dt_stable, frictionless);
  EXPECT_DOUBLE_EQ(resolved("viscous_coulomb", 0, 0).dt_stable, frictionless);
  EXPECT_EQ(resolved("paper_linear", 0, 0).stiffest_mode.find("tangential"), std::string::npos);
}

TEST(StableBound, WithFrictionTheTangentialRotationalModeIsStricter) {
  const ResolvedContact r = resolved("paper_linear", 1, 1);
  EXPECT_LT(r.dt_stable, resolved("frictionless", 1, 1).dt_stable);
  // The packing's common rotation (the tangential springs of every contact at once) is the fastest
  // mode of Table 1's bed with friction.
  EXPECT_EQ(r.stiffest_mode, "hexagonal packing (d_min)");
  // Friction at one kind of contact only: that contact's mode still counts.
  EXPECT_LT(resolved("paper_linear", 1, 0).dt_stable, resolved("frictionless", 1, 1).dt_stable);
}

}  // namespace
}  // namespace shaker

namespace shaker {
namespace {

TEST(HertzCalibration, AnOverdampedReferenceIsRefusedNamingTheDashpot) {
  // A fuzzer-found input: an overdamped wall dashpot left the Hertz calibration integrating an
  // impact that never ends. There is no restitution or contact time to match: a SpecError.
  json spec = test::read_json(test::source_dir() / "experiments/baseline.json");
  spec["contact_model"] = "hertz_mindlin";
  spec["materials"]["particle_wall"]["nu_n"] = 5.01667;
  const auto e = test::spec_error_of([&] { resolve_contact(parse_scene(spec)); });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->path(), "/materials/particle_wall/nu_n");
  EXPECT_NE(std::string(e->what()).find("overdamped"), std::string::npos) << e->what();
}

}  // namespace
}  // namespace shaker
