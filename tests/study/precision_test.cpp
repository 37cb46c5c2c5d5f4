// `shaker precision` end to end: the contact-level work-precision cases converge to their closed
// forms on the native backend, Box2D applies the requested restitution at every step size, and the
// CSV has a row per (backend, case, setting, quantity).

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;

const double kFractions[] = {0.2, 0.1, 0.05, 0.02, 0.01};

json run_precision(const std::string& backend, const test::TempDir& dir) {
  auto r = test::run_shaker("precision --backend " + backend + " --repeat 1 --json --out '" + dir.path().string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  auto start = r.output.find('{');
  if (start == std::string::npos) {
    ADD_FAILURE() << "no JSON in: " << r.output;
    return json::object();
  }
  return json::parse(r.output.substr(start));
}

const json& row(const json& out, const std::string& backend, const std::string& case_name, double fraction) {
  for (const auto& r : out["rows"])
    if (r["backend"] == backend && r["case"] == case_name && std::abs(r["fraction_of_t_c"].get<double>() - fraction) < 1e-12)
      return r;
  static const json none = json::object();
  ADD_FAILURE() << "no row " << backend << " " << case_name << " " << fraction;
  return none;
}

double err(const json& r, const char* q) { return std::abs(r["quantities"][q]["rel_error"].get<double>()); }

std::vector<std::string> csv_lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

TEST(Precision, NativeConvergesToTheClosedForms) {
  test::TempDir dir;
  json out = run_precision("native", dir);
  ASSERT_TRUE(out.contains("rows"));
  for (const char* c : {"normal_pair", "normal_wall"}) {
    for (double f : {0.02, 0.01}) {
      const json& r = row(out, "native", c, f);
      EXPECT_LT(err(r, "e"), 5e-3) << c << " at t_c*" << f;
      EXPECT_LT(err(r, "t_c"), 0.02) << c << " at t_c*" << f;
    }
    // Convergence: the finest setting is not worse than the coarsest.
    for (const char* q : {"e", "t_c"})
      EXPECT_LE(err(row(out, "native", c, 0.01), q), err(row(out, "native", c, 0.2), q)) << c << " " << q;
  }
  // Oblique sliding: the Coulomb sliding closed form (with the compressive impulse) at the fine steps.
  // Its errors are not monotone in dt (1e-4 at t_c/5, 5e-4 at t_c/10), so no convergence check here.
  for (double f : {0.02, 0.01})
    for (const char* q : {"e", "dvt", "omega", "beta"})
      EXPECT_LT(err(row(out, "native", "oblique_sliding", f), q), q[0] == 'e' ? 5e-3 : 2e-3) << q << " at t_c*" << f;
  // The time-to-error rows exist for both epsilons.
  ASSERT_EQ(out["time_to_error"].size(), 2u);
  EXPECT_TRUE(out["time_to_error"][0]["reached"].get<bool>());  // 1e-2 is reached

  // The CSV: a row per (case, setting) and quantity, written where asked.
  auto lines = csv_lines(dir / "contact_precision.csv");
  ASSERT_GT(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("backend,case,setting,fraction_of_t_c,dt_s,quantity,", 0), 0u) << lines[0];
  std::set<std::string> keys;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::stringstream ss(lines[i]);
    std::string b, c, s;
    std::getline(ss, b, ',');
    std::getline(ss, c, ',');
    std::getline(ss, s, ',');
    keys.insert(b + "|" + c + "|" + s);
  }
  for (const char* c : {"normal_pair", "normal_wall", "oblique_sliding"})
    for (const char* s : {"t_c/5", "t_c/10", "t_c/20", "t_c/50", "t_c/100"})
      EXPECT_TRUE(keys.count(std::string("native|") + c + "|" + s)) << c << " " << s;
}

TEST(Precision, Box2DAppliesTheRequestedRestitutionAtEveryStep) {
  test::TempDir dir;
  json out = run_precision("box2d", dir);
  ASSERT_TRUE(out.contains("rows"));
  const double e_req = out["backend_settings"]["box2d"]["restitution_pw"].get<double>();
  EXPECT_NEAR(e_req, out["closed_forms"]["wall"]["e"].get<double>(), 1e-6);
  for (const char* c : {"normal_pair", "normal_wall", "oblique_sliding"})
    for (double f : kFractions) {
      const json& r = row(out, "box2d", c, f);
      EXPECT_LT(err(r, "e"), 0.02) << c << " at t_c*" << f;
    }
  // No contact duration for a rigid impulse contact: reported, without a closed-form error.
  const json& tc = row(out, "box2d", "normal_pair", 0.1)["quantities"]["t_c_steps"];
  EXPECT_EQ(tc["closed_form"], "n/a");
  EXPECT_EQ(tc["rel_error"], "n/a");
  EXPECT_TRUE(std::filesystem::exists(dir / "contact_precision.csv"));
}

TEST(Precision, BadArgumentsExitWithStatus2) {
  test::TempDir dir;
  EXPECT_EQ(test::run_shaker("precision --backend nope --out '" + dir.path().string() + "'").exit_code, 2);
  EXPECT_EQ(test::run_shaker("precision --repeat 0 --out '" + dir.path().string() + "'").exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "contact_precision.csv"));
}

}  // namespace
}  // namespace shaker
