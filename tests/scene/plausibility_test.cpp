// Plausibility warnings: each names its field for a value far outside granular practice, and the
// paper's baseline gets none.

#include <gtest/gtest.h>

#include "scene/plausibility.h"
#include "scene/scene_json.h"
#include "support/test_support.h"

namespace shaker {
namespace {

std::vector<std::string> fields(const nlohmann::json& spec) {
  std::vector<std::string> f;
  for (const auto& w : plausibility_warnings(parse_scene(spec))) f.push_back(w.field);
  return f;
}

nlohmann::json baseline() { return test::read_json(test::source_dir() / "experiments/baseline.json"); }

TEST(Plausibility, TheBaselineHasNoWarning) { EXPECT_TRUE(fields(baseline()).empty()); }

TEST(Plausibility, EachOddValueNamesItsField) {
  auto s = baseline();
  s["particles"]["diameter"] = {{"min", 0.9e-6}, {"max", 1.1e-6}};  // micrometres as millimetres
  EXPECT_EQ(fields(s), std::vector<std::string>{"particles.diameter"});
  s = baseline();
  s["particles"]["density"] = 2.5;  // g/cm^3
  EXPECT_EQ(fields(s), std::vector<std::string>{"particles.density"});
  s = baseline();
  s["vibration"] = {{"frequency", 2000}, {"amplitude_over_d", 0.001}};  // Γ = 16.1: only f is odd
  EXPECT_EQ(fields(s), std::vector<std::string>{"vibration.frequency"});
  s = baseline();
  s["vibration"] = {{"frequency", 20}, {"gamma", 25}};
  EXPECT_EQ(fields(s), std::vector<std::string>{"vibration.amplitude"});
}

}  // namespace
}  // namespace shaker
