// Fig. 1 displacement-per-cycle field on prescribed motions.

#include <gtest/gtest.h>

#include "observe/displacement_field.h"
#include "observe/synthetic_run.h"

namespace shaker {
namespace {

constexpr double d = 1e-3;

TEST(ObserveDisplacementField, UniformTranslationIsMeasuredInTheContainerFrame) {
  test::SyntheticRun run;
  run.ctx = test::table1_context(8, 20);
  std::vector<double> x0, y0;
  test::lattice(50 * d, 25 * d, d, 5, x0, y0);
  const double dx = 0.01 * d, dy = -0.02 * d;
  // The lab positions carry the container's displacement; make it non-zero at the phase-0 frames too.
  run.container_offset = [](long c, long) { return 0.3 * d * (c % 3); };
  run.state = [&](long c, long k, ParticleState& s) {
    std::vector<double> x(x0.size()), y(y0.size());
    for (std::size_t i = 0; i < x0.size(); ++i) x[i] = x0[i] + c * dx, y[i] = y0[i] + 1.5 * d + c * dy;
    test::fill_state(s, x, y, run.container(c, k));
  };
  DisplacementField obs;
  run.drive({&obs});
  const nlohmann::json j = obs.finish();
  EXPECT_EQ(j["file"], "displacement_field.csv");
  EXPECT_DOUBLE_EQ(j["bin_d"].get<double>(), 2);
  EXPECT_EQ(j["nx"].get<int>(), 25);
  EXPECT_NEAR(j["bin_x_m"].get<double>(), 2 * d, 1e-15);
  EXPECT_NEAR(j["mean_dx_per_cycle_m"].get<double>(), dx, 1e-15);
  EXPECT_NEAR(j["mean_dy_per_cycle_m"].get<double>(), dy, 1e-15);
  long filled = 0;
  for (const auto& b : obs.bins()) {
    if (b.n == 0) continue;
    ++filled;
    EXPECT_NEAR(b.dx, dx, 1e-15);
    EXPECT_NEAR(b.dy, dy, 1e-15);
    EXPECT_LT(b.se_dy, 1e-15);
  }
  EXPECT_GT(filled, 25 * 12);
  // CSV: a header and one row per bin.
  ASSERT_EQ(obs.files().size(), 1u);
  const std::string csv = obs.files()[0].second;
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "ix,iy,x_m,y_m,n,dx_m,dy_m,se_dx_m,se_dy_m");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + j["nx"].get<long>() * j["ny"].get<long>());
}

TEST(ObserveDisplacementField, RigidRotationGivesTheLocalVelocityWithStandardErrors) {
  test::SyntheticRun run;
  run.ctx = test::table1_context(4, 40);
  std::vector<double> x0, y0;
  test::lattice(50 * d, 25 * d, d, 6, x0, y0);
  const double xc = 12 * d, yc = 13 * d, R = 10 * d, theta = 0.01;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.02 * d);
  std::vector<double> nx(x0.size() * 41), ny(x0.size() * 41);
  for (double& v : nx) v = noise(rng);
  for (double& v : ny) v = noise(rng);
  run.state = [&](long c, long k, ParticleState& s) {
    std::vector<double> x = x0, y = y0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double rx = x0[i] - xc, ry = y0[i] - yc;
      if (rx * rx + ry * ry < R * R) {
        const double a = c * theta;
        x[i] = xc + std::cos(a) * rx - std::sin(a) * ry, y[i] = yc + std::sin(a) * rx + std::cos(a) * ry;
      }
      x[i] += nx[c * x0.size() + i], y[i] += ny[c * x0.size() + i];
    }
    test::fill_state(s, x, y, run.container(c, k));
  };
  DisplacementField obs;
  run.drive({&obs});
  obs.finish();
  // The bin centred at (xc - 5 d, yc + 1 d) (ix = 3, iy = 7, centre (7 d, 15 d)): dy = theta (x - xc) < 0.
  const auto& b = obs.bins()[7 * obs.nx() + 3];
  EXPECT_NEAR(b.x, 7 * d, 1e-12);
  EXPECT_NEAR(b.y, 15 * d, 1e-12);
  EXPECT_NEAR(b.dy, theta * (7 * d - xc), 0.1 * theta * 5 * d);
  EXPECT_NEAR(b.dx, -theta * (15 * d - yc), 0.3 * theta * 2 * d);
  // Noise of 0.02 d per position, ~4 particles per bin: a standard error of order 0.02 d / sqrt(4 * 40).
  EXPECT_GT(b.se_dy, 0.0005 * d);
  EXPECT_LT(b.se_dy, 0.01 * d);
}

TEST(ObserveDisplacementField, StaticSceneIsNotApplicable) {
  RunContext ctx;
  DisplacementField obs;
  obs.begin(ctx);
  EXPECT_FALSE(obs.finish()["applicable"].get<bool>());
  EXPECT_TRUE(obs.files().empty());
}

}  // namespace
}  // namespace shaker
