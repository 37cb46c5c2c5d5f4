// The Coulomb cap on a tensile normal force (the unclamped dashpot's tail, F_n < 0): none by
// default (mu max(F_n, 0)), mu |F_n| with native.coulomb_cap = "abs_normal"; a compressive contact
// is capped at mu F_n either way.

#include <cmath>

#include <gtest/gtest.h>

#include "contact/tangential_kernels.h"
#include "contact/contact_law.h"
#include "scene/scene_json.h"
#include "util/spec_error.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

PairLaw law(bool abs_cap) {
  PairLaw p;
  p.k_n = 10580, p.k_t = 10580, p.mu = 0.5, p.gamma_t = 1.0, p.tensile_cap = abs_cap ? 1.0 : 0.0;
  return p;
}

TEST(CoulombCap, TensileTailSlidesFreelyByDefaultAndAtMuAbsFnOtherwise) {
  // A large slip (the spring alone would give 10580 * 1e-4 = 1.058 N) against F_n = -0.2 N.
  for (bool abs_cap : {false, true}) {
    double xi = 0;
    const double ft = TangentialKernel<TangentialModel::SpringCoulomb>::force(1.0, -0.2, 1e-6, 1e-4, xi, law(abs_cap));
    EXPECT_DOUBLE_EQ(std::abs(ft), abs_cap ? 0.5 * 0.2 : 0.0) << abs_cap;
    EXPECT_LT(ft, abs_cap ? 0.0 : 1.0);  // opposing the slip
    double none = 0;
    const double fv = TangentialKernel<TangentialModel::ViscousCoulomb>::force(1.0, -0.2, 1e-6, 1e-4, none, law(abs_cap));
    EXPECT_DOUBLE_EQ(std::abs(fv), abs_cap ? 0.1 : 0.0) << abs_cap;
  }
  double xi = 0;  // compressive: mu F_n either way
  EXPECT_DOUBLE_EQ(TangentialKernel<TangentialModel::SpringCoulomb>::force(1.0, 0.2, 1e-6, 1e-4, xi, law(true)), -0.1);
  xi = 0;
  EXPECT_DOUBLE_EQ(TangentialKernel<TangentialModel::SpringCoulomb>::force(1.0, 0.2, 1e-6, 1e-4, xi, law(false)), -0.1);
}

TEST(CoulombCap, SpecChoosesTheCap) {
  nlohmann::json s = test::small_shaken_bed(100, 10);
  EXPECT_FALSE(parse_scene(s).native.coulomb_cap_abs_normal);
  s["native"] = {{"coulomb_cap", "abs_normal"}};
  EXPECT_TRUE(parse_scene(s).native.coulomb_cap_abs_normal);
  EXPECT_EQ(resolve_contact(parse_scene(s)).pw.tensile_cap, 1.0);
  s["native"] = {{"coulomb_cap", "abs"}};
  EXPECT_THROW(parse_scene(s), SpecError);
}

}  // namespace
}  // namespace shaker
