// Convection cells (Figs. 2, 3) on prescribed particle motions with known answers.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "observe/convection_cells.h"
#include "observe/synthetic_run.h"

namespace shaker {
namespace {

constexpr double d = 1e-3;

/// A cell rotating rigidly about (xc, yc) by `theta` per cycle (counter-clockwise > 0) inside radius R.
struct RigidCell {
  double xc, yc, R, theta;
};

/// Positions after c cycles: each particle inside a cell rotated by c * theta about its centre.
void rotate(const std::vector<double>& x0, const std::vector<double>& y0, const std::vector<RigidCell>& cells, long c,
            std::vector<double>& x, std::vector<double>& y) {
  x = x0, y = y0;
  for (std::size_t i = 0; i < x0.size(); ++i) {
    for (const RigidCell& cell : cells) {
      const double rx = x0[i] - cell.xc, ry = y0[i] - cell.yc;
      if (rx * rx + ry * ry >= cell.R * cell.R) continue;
      const double a = c * cell.theta, ca = std::cos(a), sa = std::sin(a);
      x[i] = cell.xc + ca * rx - sa * ry;
      y[i] = cell.yc + sa * rx + ca * ry;
    }
  }
}

/// Runs the convection observer on phase-0 positions given by `pos(c, x, y)`.
nlohmann::json run_convection(ConvectionCells& obs, int cycles,
                              const std::function<void(long, std::vector<double>&, std::vector<double>&)>& pos) {
  test::SyntheticRun run;
  run.ctx = test::table1_context(4, cycles);
  std::vector<double> x, y;
  run.state = [&](long c, long k, ParticleState& s) {
    pos(c, x, y);
    test::fill_state(s, x, y, run.container(c, k));
  };
  run.drive({&obs});
  return obs.finish();
}

TEST(ObserveConvection, PrescribedRigidCirculationGivesItsCentre) {
  std::vector<double> x0, y0;
  test::lattice(50 * d, 25 * d, d, 7, x0, y0);
  // Left cell counter-clockwise (down at the left wall), right cell clockwise (down at the right wall).
  const std::vector<RigidCell> cells = {{11 * d, 15 * d, 9 * d, 0.02}, {37 * d, 12 * d, 10 * d, -0.02}};
  ConvectionCells obs;
  const nlohmann::json j = run_convection(obs, 100, [&](long c, auto& x, auto& y) { rotate(x0, y0, cells, c, x, y); });

  // Centre, w, h.
  EXPECT_NEAR(obs.left().centre.x, 11 * d, 0.5 * d);
  EXPECT_NEAR(obs.left().centre.y, 15 * d, 0.5 * d);
  EXPECT_NEAR(obs.right().centre.x, 37 * d, 0.5 * d);
  EXPECT_NEAR(obs.right().centre.y, 12 * d, 0.5 * d);
  EXPECT_NEAR(j["left"]["w_over_d"].get<double>(), 11, 0.5);
  EXPECT_NEAR(j["left"]["h_over_d"].get<double>(), 15, 0.5);
  EXPECT_NEAR(j["left"]["h_over_H"].get<double>(), 15.0 / 25, 0.02);
  EXPECT_NEAR(j["right"]["w_over_d"].get<double>(), 13, 0.5);
  EXPECT_NEAR(j["right"]["h_over_d"].get<double>(), 12, 0.5);
  // Flux through the wall-to-centre segment of a rigid rotation at density n = 1/d^2:
  // n theta (R^2 - <(y - yc)^2>) / 2 with <(y - yc)^2> = 0.5 d^2 over the 5 lines of +-1 d.
  const double J_left = 0.02 * (81 - 0.5) / 2, J_right = 0.02 * (100 - 0.5) / 2;
  EXPECT_NEAR(j["left"]["J_per_cycle"].get<double>(), J_left, 0.1 * J_left);
  EXPECT_NEAR(j["right"]["J_per_cycle"].get<double>(), J_right, 0.1 * J_right);
  EXPECT_EQ(j["left"]["J_direction"], "down");
  EXPECT_EQ(j["right"]["J_direction"], "down");
  // The wall band (3 d) reaches into the left cell, which moves down there; the right cell stops
  // 3 d short of its wall, so nothing in that band moves.
  EXPECT_EQ(j["left"]["direction"], "down");
  EXPECT_LT(j["left"]["band_dy_rel_over_d_per_cycle"].get<double>(), 0);
  EXPECT_EQ(j["right"]["direction"], "none");
  // A rigid rotation is pure circulation: nothing crosses a segment upward on the wall side of the centre,
  // and there is no net flux through a whole line.
  EXPECT_LT(j["left"]["J_up_per_cycle"].get<double>(), 0.02 * J_left);
  EXPECT_LT(j["right"]["J_up_per_cycle"].get<double>(), 0.02 * J_right);
  EXPECT_NEAR(j["left"]["compaction_share_per_cycle"].get<double>(), 0, 0.02 * J_left);
  // Intervals exist and contain the estimates.
  for (const char* side : {"left", "right"}) {
    for (const char* key : {"w_over_d", "h_over_d", "h_over_H", "J_per_cycle", "J_down_per_cycle", "J_up_per_cycle"}) {
      const auto& ci = j[side]["ci95"][key];
      ASSERT_TRUE(ci.is_array()) << side << " " << key;
      EXPECT_LE(ci[0].get<double>(), j[side][key].get<double>() + 1e-12) << side << " " << key;
      EXPECT_GE(ci[1].get<double>(), j[side][key].get<double>() - 1e-12) << side << " " << key;
    }
  }
  ASSERT_EQ(obs.files().size(), 1u);
  EXPECT_EQ(obs.files()[0].first, "stream_function.csv");
}

TEST(ObserveConvection, ReversedCirculationAtOneWallReadsUp) {
  std::vector<double> x0, y0;
  test::lattice(50 * d, 25 * d, d, 8, x0, y0);
  const std::vector<RigidCell> cells = {{12 * d, 14 * d, 9 * d, -0.02}, {38 * d, 14 * d, 9 * d, -0.02}};
  ConvectionCells obs;
  const nlohmann::json j = run_convection(obs, 60, [&](long c, auto& x, auto& y) { rotate(x0, y0, cells, c, x, y); });
  EXPECT_EQ(j["left"]["J_direction"], "up");
  EXPECT_EQ(j["right"]["J_direction"], "down");
  EXPECT_LT(j["left"]["J_per_cycle"].get<double>(), 0);
  EXPECT_NEAR(j["left"]["w_over_d"].get<double>(), 12, 0.5);
  EXPECT_NEAR(j["left"]["h_over_d"].get<double>(), 14, 0.5);
}

TEST(ObserveConvection, WallBandReadsTheFlowNextToEachWall) {
  // Cells that touch their walls: counter-clockwise at both, so down at the left wall and up at the
  // right one; the band's direction needs no cell centre.
  std::vector<double> x0, y0;
  test::lattice(50 * d, 25 * d, d, 9, x0, y0);
  const std::vector<RigidCell> cells = {{10 * d, 13 * d, 10 * d, 0.02}, {40 * d, 13 * d, 10 * d, 0.02}};
  ConvectionCells obs;
  const nlohmann::json j = run_convection(obs, 60, [&](long c, auto& x, auto& y) { rotate(x0, y0, cells, c, x, y); });
  EXPECT_EQ(j["left"]["direction"], "down");
  EXPECT_EQ(j["right"]["direction"], "up");
  EXPECT_GT(j["left"]["band_flux_down_per_cycle"].get<double>(), 0);
  EXPECT_LT(j["right"]["band_flux_down_per_cycle"].get<double>(), 0);
  EXPECT_TRUE(j["left"]["ci95"]["band_dy_rel_over_d_per_cycle"].is_array());
  EXPECT_EQ(j["band"]["width_over_d"].get<double>(), 3.0);
}

/// Particles rattle about fixed homes (iid Gaussian, sigma = 0.05 d per axis), optionally all
/// drifting down by `drift` per cycle (a compacting bed).
void rattle(const std::vector<double>& hx, const std::vector<double>& hy, std::uint32_t seed, double drift, long c,
            std::vector<double>& x, std::vector<double>& y) {
  std::mt19937 rng(seed * 100003u + static_cast<std::uint32_t>(c));
  std::normal_distribution<double> n(0, 0.05 * d);
  x.resize(hx.size()), y.resize(hy.size());
  for (std::size_t i = 0; i < hx.size(); ++i) x[i] = hx[i] + n(rng), y[i] = hy[i] + n(rng) - drift * c;
}

TEST(ObserveConvection, PureNoiseGivesDirectionNone) {
  std::vector<double> hx, hy;
  test::lattice(50 * d, 25 * d, d, 3, hx, hy);
  for (std::size_t i = 0; i < hx.size(); ++i) hy[i] += 0.5 * d;  // keep the rattle above the floor
  // 20 independent runs: a 95 % interval calls a direction in about 5 % of the 40 wall readings
  // (the cross-fitted interval keeps the search for the extremum from inflating that).
  int called = 0;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    ConvectionCells obs;
    const nlohmann::json j = run_convection(obs, 60, [&](long c, auto& x, auto& y) { rattle(hx, hy, seed, 0, c, x, y); });
    called += j["left"]["direction"] != "none";
    called += j["right"]["direction"] != "none";
  }
  EXPECT_LE(called, 6);
}

TEST(ObserveConvection, UniformCompactionDriftIsNotADirection) {
  std::vector<double> hx, hy;
  test::lattice(50 * d, 25 * d, d, 4, hx, hy);
  for (std::size_t i = 0; i < hx.size(); ++i) hy[i] += 1.5 * d;
  const double drift = 0.01 * d;  // per cycle, every particle
  int called = 0;
  double share = 0;
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    ConvectionCells obs;
    const nlohmann::json j =
        run_convection(obs, 60, [&](long c, auto& x, auto& y) { rattle(hx, hy, seed, drift, c, x, y); });
    called += j["left"]["direction"] != "none";
    called += j["right"]["direction"] != "none";
    // The raw downward count through the wall segment carries the drift: n drift w.
    share += j["left"]["compaction_share_per_cycle"].get<double>() / (0.01 * j["left"]["w_over_d"].get<double>());
  }
  EXPECT_LE(called, 2);
  EXPECT_NEAR(share / 5, 1.0, 0.3);
}

TEST(ObserveConvection, StaticSceneIsNotApplicable) {
  RunContext ctx;
  ctx.d_mean = d;
  ctx.width = 50 * d;
  ConvectionCells obs;
  obs.begin(ctx);
  const nlohmann::json j = obs.finish();
  EXPECT_FALSE(j["applicable"].get<bool>());
  EXPECT_EQ(obs.status(), "ok");
  EXPECT_TRUE(obs.files().empty());
}

}  // namespace
}  // namespace shaker
