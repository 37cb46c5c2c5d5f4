// The free surface at phase 0 and the heap, on beds of known shape.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "observe/surface_profile.h"
#include "observe/synthetic_run.h"

namespace shaker {
namespace {

constexpr double d = 1e-3;

// Columns of stacked discs one diameter apart, x in [x0, x1): each disc column's top at top(x).
void stacked_bed(double x0, double x1, const std::function<double(double)>& top, std::vector<double>& x,
                 std::vector<double>& y) {
  x.clear(), y.clear();
  for (double cx = x0 + 0.5 * d; cx < x1; cx += d)
    for (double cy = 0.5 * d; cy + 0.5 * d <= top(cx) + 1e-12; cy += d) x.push_back(cx), y.push_back(cy);
}

nlohmann::json run_bed(const Scene& scene, int cycles, const std::function<void(long, std::vector<double>&, std::vector<double>&)>& bed) {
  test::SyntheticRun run;
  run.ctx = test::table1_context(8, cycles);
  run.ctx.scene = &scene;
  run.ctx.settled_height = 20 * d;
  run.container_offset = [](long c, long) { return 0.4 * d * (c % 2); };  // the frame is the container's
  run.state = [&](long c, long k, ParticleState& s) {
    std::vector<double> x, y;
    bed(c, x, y);
    test::fill_state(s, x, y, run.container(c, k));
  };
  SurfaceProfile obs;
  run.drive({&obs});
  nlohmann::json j = obs.finish();
  j["csv"] = obs.files().empty() ? "" : obs.files()[0].second;
  return j;
}

Scene box(double tilt_deg = 0) {
  Scene s;
  s.container.width = 50 * d;
  s.container.tilt_left = s.container.tilt_right = tilt_deg * std::numbers::pi / 180;
  return s;
}

TEST(ObserveSurfaceProfile, AFlatBedHasNoHeap) {
  const Scene s = box();
  const auto j = run_bed(s, 20, [](long, auto& x, auto& y) { stacked_bed(0, 50 * d, [](double) { return 20 * d; }, x, y); });
  EXPECT_EQ(j["columns"].get<int>(), 25);
  EXPECT_NEAR(j["column_width_m"].get<double>(), 2 * d, 1e-15);
  EXPECT_NEAR(j["centre_over_d"].get<double>(), 20, 1e-9);
  EXPECT_NEAR(j["left_over_d"].get<double>(), 20, 1e-9);
  EXPECT_NEAR(j["right_over_d"].get<double>(), 20, 1e-9);
  EXPECT_NEAR(j["heap_over_d"].get<double>(), 0, 1e-9);
  EXPECT_EQ(j["cycles"].get<long>(), 20);
}

TEST(ObserveSurfaceProfile, AMoundInTheMiddleThirdIsAHeapAndADipIsNegative) {
  const Scene s = box();
  // Middle third of 25 columns: columns 8..16, x in [16 d, 34 d).
  auto mound = [](double h) {
    return [h](double x) { return (x >= 16 * d && x < 34 * d) ? h : 20 * d; };
  };
  const auto up = run_bed(s, 20, [&](long, auto& x, auto& y) { stacked_bed(0, 50 * d, mound(24 * d), x, y); });
  EXPECT_NEAR(up["heap_over_d"].get<double>(), 4, 1e-9);
  const auto down = run_bed(s, 20, [&](long, auto& x, auto& y) { stacked_bed(0, 50 * d, mound(17 * d), x, y); });
  EXPECT_NEAR(down["heap_over_d"].get<double>(), -3, 1e-9);
  // A surface raised only at the walls (the outermost 4 d) is a dip of the same kind.
  auto rim = [](double x) { return (x < 4 * d || x >= 46 * d) ? 23 * d : 20 * d; };
  const auto r = run_bed(s, 20, [&](long, auto& x, auto& y) { stacked_bed(0, 50 * d, rim, x, y); });
  EXPECT_NEAR(r["heap_over_d"].get<double>(), -3, 1e-9);
  EXPECT_NEAR(r["left_over_d"].get<double>(), 23, 1e-9);
}

TEST(ObserveSurfaceProfile, TheColumnsFollowWallsThatLeanOutward) {
  // At 10 degrees the faces at H = 20 d stand 3.53 d beyond the floor's ends: the span is 57.05 d.
  const Scene s = box(10);
  const double off = 20 * d * std::tan(10 * std::numbers::pi / 180);
  const auto j = run_bed(s, 10, [&](long, auto& x, auto& y) {
    stacked_bed(-off, 50 * d + off, [](double) { return 20 * d; }, x, y);
  });
  EXPECT_EQ(j["columns"].get<int>(), 29);
  EXPECT_NEAR(j["span_m"][0].get<double>(), -off, 1e-15);
  EXPECT_NEAR(j["span_m"][1].get<double>(), 50 * d + off, 1e-15);
  EXPECT_NEAR(j["left_over_d"].get<double>(), 20, 1e-9);
  EXPECT_NEAR(j["right_over_d"].get<double>(), 20, 1e-9);
  EXPECT_NEAR(j["heap_over_d"].get<double>(), 0, 1e-9);
}

TEST(ObserveSurfaceProfile, AHeapThatComesAndGoesAveragesWithAnIntervalAroundIt) {
  const Scene s = box();
  auto bed = [](long c, auto& x, auto& y) {
    const double h = (c % 2 == 0) ? 24 * d : 20 * d;  // +4 d on even cycles, flat on odd ones
    stacked_bed(0, 50 * d, [h](double xx) { return (xx >= 16 * d && xx < 34 * d) ? h : 20 * d; }, x, y);
  };
  const auto j = run_bed(s, 40, bed);
  EXPECT_NEAR(j["heap_over_d"].get<double>(), 2, 1e-9);
  // Blocks of 4 cycles hold two of each: the block means are all 2, so the interval is tight around it.
  EXPECT_LE(j["ci95"]["heap_over_d"][0].get<double>(), 2 + 1e-9);
  EXPECT_GE(j["ci95"]["heap_over_d"][1].get<double>(), 2 - 1e-9);
  // The profile file: one row per column with the mean surface.
  const std::string csv = j["csv"];
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "column,x_m,height_m,lo_m,hi_m,cycles");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 26);
}

TEST(ObserveSurfaceProfile, EmptyColumnsAndDiscsOutsideTheSpanAreLeftOut) {
  const Scene s = box();
  const auto j = run_bed(s, 10, [](long, auto& x, auto& y) {
    // Discs only in x < 40 d: the right wall's columns are empty; one stray disc beyond the right wall.
    stacked_bed(0, 40 * d, [](double) { return 20 * d; }, x, y);
    x.push_back(60 * d), y.push_back(50 * d);
  });
  EXPECT_TRUE(j["right_over_d"].is_null());
  EXPECT_TRUE(j["heap_over_d"].is_null());
  EXPECT_NEAR(j["left_over_d"].get<double>(), 20, 1e-9);
}

TEST(ObserveSurfaceProfile, NotApplicableWithoutCyclesOrSettledHeight) {
  const Scene s = box();
  RunContext ctx = test::table1_context(8, 0);
  ctx.scene = &s;
  SurfaceProfile obs;
  obs.begin(ctx);
  EXPECT_FALSE(obs.finish()["applicable"].get<bool>());
  ctx = test::table1_context(8, 5);
  ctx.scene = &s;
  ctx.settled_height = 0;
  obs.begin(ctx);
  EXPECT_FALSE(obs.finish()["applicable"].get<bool>());
  EXPECT_TRUE(obs.files().empty());
}

}  // namespace
}  // namespace shaker
