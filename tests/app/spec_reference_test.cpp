// The spec reference is generated from the loader: the committed page is what `shaker
// spec-reference` prints, and a typo'd field's error points at its entry.

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace shaker {
namespace {

TEST(SpecReference, TheCommittedPageIsTheGeneratedOne) {
  auto r = test::run_shaker("spec-reference");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string committed = test::read_text(test::source_dir() / "docs/spec_reference.md");
  EXPECT_TRUE(r.output == committed)
      << "docs/spec_reference.md is stale: regenerate it with ./build/shaker spec-reference > docs/spec_reference.md";
}

TEST(SpecReference, EveryFieldHasItsTypeRangeAndDefaultFromTheLoader) {
  const std::string page = test::read_text(test::source_dir() / "docs/spec_reference.md");
  // The loader's own checks: mu in [0, 1000], default 0; the step's range (0, 1] s; Box2D's
  // steps per cycle an integer in [10, 1e6] that the native backend ignores.
  EXPECT_NE(page.find("`materials.particle_particle.mu` | number | - | in [0, 1000] | `0` |"), std::string::npos);
  EXPECT_NE(page.find("`time_step.dt` | number | s | in (0, 1] |"), std::string::npos);
  EXPECT_NE(page.find("`box2d.steps_per_cycle` | integer | steps | in [10, 1e+06] | `2000` | Box2D; native ignores it |"),
            std::string::npos);
}

TEST(SpecReference, ATypoedFieldsErrorLinksToItsEntry) {
  test::TempDir dir;
  auto spec = test::read_json(test::source_dir() / "experiments/baseline.json");
  spec["materials"]["particle_particle"]["k_nn"] = 1;
  test::write_json(dir / "s.json", spec);
  auto r = test::run_shaker("validate '" + (dir / "s.json").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("did you mean \"k_n\"?"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("see docs/spec_reference.md#materials.particle_particle.k_n"), std::string::npos) << r.output;
  const std::string page = test::read_text(test::source_dir() / "docs/spec_reference.md");
  EXPECT_NE(page.find("<a id=\"materials.particle_particle.k_n\"></a>"), std::string::npos);
}

}  // namespace
}  // namespace shaker
