// The v2 estimators on the committed runs whose answers are known without the paper: the
// frictionless-wall and sub-take-off controls must read no wall flow, the Table 1 bed a downward one,
// and the impact window must hold the side-wall force peak of the phase profile.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace shaker {
namespace {

using nlohmann::json;

json committed(const std::string& run) {
  const auto file = test::source_dir() / "results" / "baseline" / run / "result.json";
  if (!std::filesystem::exists(file)) return json();
  return test::read_json(file);
}

bool has_band(const json& r) { return r.contains("observables") && r["observables"]["convection"]["left"].contains("band_dy_rel_over_d_per_cycle"); }

TEST(ObserveCommittedControls, FrictionlessWallsAndNoTakeOffReadNoWallFlow) {
  for (const char* run : {"native_mu_pw_0", "native_a_0.5"}) {
    const json r = committed(run);
    if (r.is_null() || !has_band(r)) GTEST_SKIP() << "no committed v2 record of " << run;
    for (const char* wall : {"left", "right"}) {
      const json& c = r["observables"]["convection"][wall];
      EXPECT_EQ(c["direction"], "none") << run << " " << wall;
      const json& ci = c["ci95"]["band_dy_rel_over_d_per_cycle"];
      EXPECT_LE(ci[0].get<double>(), 0) << run << " " << wall;
      EXPECT_GE(ci[1].get<double>(), 0) << run << " " << wall;
    }
  }
}

TEST(ObserveCommittedControls, TheTable1BedFlowsDownAtBothWallsOnBothBackends) {
  for (const char* run : {"native", "box2d"}) {
    const json r = committed(run);
    if (r.is_null() || !has_band(r)) GTEST_SKIP() << "no committed v2 record of " << run;
    for (const char* wall : {"left", "right"}) EXPECT_EQ(r["observables"]["convection"][wall]["direction"], "down") << run << " " << wall;
  }
}

TEST(ObserveCommittedControls, TheImpactWindowHoldsTheSideWallForcePeak) {
  // The 5-degree bin of the largest downward side-wall force lies mostly in the impact window (the
  // peak the study reads as the impact drag).
  for (const char* run : {"native", "box2d"}) {
    const json r = committed(run);
    if (r.is_null() || !has_band(r)) GTEST_SKIP() << "no committed v2 record of " << run;
    const json& ws = r["observables"]["wall_shear"];
    const auto& t = ws["tangential_N"];
    int peak = 0;
    for (int b = 1; b < static_cast<int>(t.size()); ++b)
      if (t[b].get<double>() < t[peak].get<double>()) peak = b;
    // The window fractions of each bin are in wall_shear.csv.
    std::ifstream csv(test::source_dir() / "results" / "baseline" / run / "wall_shear.csv");
    std::string line;
    std::getline(csv, line);
    for (int b = 0; std::getline(csv, line); ++b) {
      if (b != peak) continue;
      std::vector<double> v;
      std::stringstream ss(line);
      for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
      EXPECT_GT(v[9], 0.5) << run << ": impact fraction of the peak bin " << v[0] << " deg";
    }
  }
}

}  // namespace
}  // namespace shaker
