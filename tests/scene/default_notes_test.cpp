// validate says which physics defaults a spec relies on: a missing particle_wall block (and the
// wall restitution that follows), k_t and mu left out; a spec that states them all gets no note.

#include <string>

#include <gtest/gtest.h>

#include "scene/default_notes.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"
#include "support/test_support.h"

namespace shaker {
namespace {

bool any_contains(const std::vector<std::string>& notes, const std::string& text) {
  for (const auto& n : notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

TEST(DefaultNotes, ASpecThatStatesEveryChoiceGetsNone) {
  const nlohmann::json spec = test::small_shaken_bed(100, 10);
  EXPECT_TRUE(default_notes(spec, parse_scene(spec)).empty());
}

TEST(DefaultNotes, AMissingWallBlockCopiesThePairAndSaysTheWallRestitution) {
  nlohmann::json spec = test::small_shaken_bed(100, 10);
  spec["materials"].erase("particle_wall");
  const auto notes = default_notes(spec, parse_scene(spec));
  ASSERT_EQ(notes.size(), 1u);
  // Table 1's pair law (k_n 5289, nu_n 8.337e-3) against a wall of the mean particle's mass.
  EXPECT_NE(notes[0].find("materials.particle_wall is not given"), std::string::npos);
  EXPECT_NE(notes[0].find("e_w = 0.85"), std::string::npos) << notes[0];
}

TEST(DefaultNotes, TangentialStiffnessAndFrictionLeftOut) {
  nlohmann::json spec = test::small_shaken_bed(100, 10);
  spec["materials"]["particle_particle"].erase("k_t");
  spec["materials"]["particle_wall"].erase("mu");
  const auto notes = default_notes(spec, parse_scene(spec));
  EXPECT_TRUE(any_contains(notes, "materials.particle_particle.k_t is not given: it defaults to k_n (5289 N/m)"));
  EXPECT_TRUE(any_contains(notes, "materials.particle_wall.mu is not given: it defaults to 0"));
  EXPECT_EQ(notes.size(), 2u);
}

TEST(DefaultNotes, ValidatePrintsThem) {
  test::TempDir dir;
  nlohmann::json spec = test::small_shaken_bed(100, 10);
  spec["materials"].erase("particle_wall");
  test::write_json(dir / "spec.json", spec);
  auto r = test::run_shaker("validate '" + (dir / "spec.json").string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"defaults_chosen\""), std::string::npos);
  r = test::run_shaker("validate '" + (dir / "spec.json").string() + "'");
  EXPECT_NE(r.output.find("defaults chosen for you\n  - materials.particle_wall is not given"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("materials.particle_wall is not given"), std::string::npos);
}

}  // namespace
}  // namespace shaker
