// The stable step holds for several contacts at once: the issue's chain of two 1 mm discs between
// walls 1.994 mm apart (k_t = 2/7 k_n), whose wall-disc-disc-wall mode is sqrt 2 faster than any
// single contact, is refused at a step one contact would allow; just below the stated bound it stays
// bounded, just above it grows until the guard stops it. The same for one contact alone.

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;

json chain(double dt) {
  const json pair = {{"k_n", 5289}, {"nu_n", 0}, {"k_t", 1511}, {"mu", 1.0}};
  const json wall = {{"k_n", 10580}, {"nu_n", 0}, {"k_t", 3023}, {"mu", 1.0}};
  // The discs touch the walls and overlap each other by 6 um: the chain's contacts all engaged.
  return {{"particles", {{"density", 2500}, {"list", {{{"x", 0.5e-3}, {"y", 5e-3}, {"d", 1e-3}, {"vy", 1e-3}},
                                                      {{"x", 1.494e-3}, {"y", 5e-3}, {"d", 1e-3}, {"omega", 1.0}}}}}},
          {"container", {{"width", 1.994e-3}, {"wall_height", 0.01}, {"walls", {"left", "right"}}}},
          {"materials", {{"particle_particle", pair}, {"particle_wall", wall}}},
          {"gravity", 0},
          {"time_step", {{"dt", dt}}},
          {"run", {{"duration", 4000 * dt}}}};
}

// One contact held by gravity: a disc resting on a floor, pressed by g = 1e4 m/s^2 so that the
// contact stays closed (the pair law far softer, so the floor's normal mode is the fastest).
json disc_on_floor(double dt) {
  const json pair = {{"k_n", 1000}, {"nu_n", 0}, {"k_t", 0}, {"mu", 0}};
  const json wall = {{"k_n", 10580}, {"nu_n", 0}, {"k_t", 0}, {"mu", 0}};
  return {{"particles", {{"density", 2500}, {"list", {{{"x", 5e-3}, {"y", 0.5e-3}, {"d", 1e-3}}}}}},
          {"container", {{"width", 0.01}, {"wall_height", 0.01}, {"walls", {"floor"}}}},
          {"materials", {{"particle_particle", pair}, {"particle_wall", wall}}},
          {"contact_model", "frictionless"},
          {"gravity", 1e4},
          {"time_step", {{"dt", dt}}},
          {"run", {{"settle", false}, {"duration", 4000 * dt}}}};
}

// validate's bound (s) and the mode that sets it.
std::pair<double, std::string> bound(const json& spec, const test::TempDir& dir) {
  test::write_json(dir / "b.json", spec);
  auto r = test::run_shaker("validate '" + (dir / "b.json").string() + "' --backend native --json --allow-unstable");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const json v = json::parse(r.output);
  return {v["backends"]["native"]["time_step"]["dt_stable_s"].get<double>(),
          v["backends"]["native"]["time_step"]["stiffest_mode"].get<std::string>()};
}

int run_at(const json& spec, const test::TempDir& dir, const std::string& name) {
  test::write_json(dir / (name + ".json"), spec);
  return test::run_shaker("run '" + (dir / (name + ".json")).string() + "' --out '" + (dir / name).string() +
                          "' --quiet --allow-unstable")
      .exit_code;
}

TEST(ChainBound, TheIssuesChainIsRefusedAtAStepOneContactWouldAllow) {
  test::TempDir dir;
  test::write_json(dir / "c.json", chain(1.9e-5));
  auto r = test::run_shaker("validate '" + (dir / "c.json").string() + "' --backend native");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/time_step/dt"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wall-disc-disc-wall chain"), std::string::npos) << r.output;
  // The chain's normal mode: omega^2 = (k_w + 2 k_p) / m, bound 2 / omega.
  const double m = 2500 * M_PI * 1e-9 / 6;
  const auto [b, mode] = bound(chain(1e-6), dir);
  EXPECT_EQ(mode, "wall-disc-disc-wall chain (d_min)");
  EXPECT_NEAR(b, 2 / std::sqrt((10580 + 2 * 5289) / m), 1e-9 * b);
}

TEST(ChainBound, JustBelowTheChainsBoundItStaysBoundedJustAboveItGrows) {
  test::TempDir dir;
  const double b = bound(chain(1e-6), dir).first;
  EXPECT_EQ(run_at(chain(0.97 * b), dir, "below"), 0);
  EXPECT_EQ(run_at(chain(1.03 * b), dir, "above"), 3);  // the runtime guard stops the growth
  const json failure = test::read_json(dir / "above" / "result.json")["failure"];
  EXPECT_TRUE(failure["kind"] == "energy" || failure["kind"] == "overlap" || failure["kind"] == "speed" ||
              failure["kind"] == "escape")
      << failure.dump();
}

TEST(ChainBound, JustBelowOneContactsBoundItStaysBoundedJustAboveItGrows) {
  test::TempDir dir;
  const auto [b, mode] = bound(disc_on_floor(1e-6), dir);
  EXPECT_EQ(mode, "particle-wall normal (d_min)");
  const double m = 2500 * M_PI * 1e-9 / 6;
  EXPECT_NEAR(b, 2 / std::sqrt(10580 / m), 1e-9 * b);
  EXPECT_EQ(run_at(disc_on_floor(0.97 * b), dir, "below"), 0);
  EXPECT_EQ(run_at(disc_on_floor(1.03 * b), dir, "above"), 3);
}

}  // namespace
}  // namespace shaker
