// The wall-band direction test on prescribed one-cycle displacements with known answers.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "observe/synthetic_run.h"
#include "observe/wall_band_flux.h"

namespace shaker {
namespace {

constexpr double d = 1e-3, W = 50 * d, H = 25 * d;

/// Feeds `cycles` cycles of displacements dy(i, x0, y0, c) of a jittered lattice filling W x H.
WallBandFlux run_band(int cycles, std::uint32_t seed, const std::function<double(double, double, long)>& dy) {
  std::vector<double> x, y;
  test::lattice(W, H, d, seed, x, y);
  WallBandFlux band;
  band.begin(W, d, H, cycles);
  for (long c = 0; c < cycles; ++c) {
    for (std::size_t i = 0; i < x.size(); ++i) band.add(c, x[i], y[i], dy(x[i], y[i], c));
    band.end_cycle(c);
  }
  return band;
}

TEST(ObserveWallBand, PrescribedShearInTheBandsGivesItsDirectionAndSpeed) {
  // Down at the left wall, up at the right wall (0.05 d per cycle), the whole bed compacting by
  // 0.01 d per cycle, and per-particle noise: the relative displacement is the band's own motion.
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 0.02 * d);
  const double v = 0.05 * d, drift = -0.01 * d;
  WallBandFlux band = run_band(100, 1, [&](double x, double, long) {
    const double shear = x < 3 * d ? -v : x > W - 3 * d ? v : 0.0;
    return drift + shear + noise(rng);
  });
  const WallBandFlux::Reading left = band.reading(0), right = band.reading(1);
  EXPECT_EQ(left.direction, "down");
  EXPECT_EQ(right.direction, "up");
  // The bands hold equal counts per row, so the row means are the drift: dy_rel = -+v.
  EXPECT_NEAR(left.dy_rel.value, -v, 0.05 * v);
  EXPECT_NEAR(right.dy_rel.value, v, 0.05 * v);
  EXPECT_LT(left.dy_rel.lo, -v + 0.1 * v);
  // Flux: particles in the band times their speed over the band's depth.
  EXPECT_NEAR(left.flux_down.value, left.particles.value * v / (0.8 * H), 0.05 * left.flux_down.value);
  EXPECT_NEAR(right.flux_down.value, -right.particles.value * v / (0.8 * H), 0.05 * left.flux_down.value);
  // The band: 3 d wide, 0.1 H to 0.9 H deep; the lattice has 3 columns in each band.
  EXPECT_NEAR(left.particles.value, 3 * 20, 6);
}

TEST(ObserveWallBand, TheBandOfALeaningWallLeansWithIt) {
  // Walls leaning outward by 20 degrees; particles on a lattice inside the leaning container, those
  // within 3 d of a face (measured along its normal) going down 0.05 d per cycle, the rest still.
  ContainerSpec c;
  c.width = W, c.tilt_left = c.tilt_right = 20 * M_PI / 180;
  const SideWallFrame l = side_wall_frame(c, true), r = side_wall_frame(c, false);
  std::vector<double> x, y;
  for (double yy = 0.5 * d; yy < H; yy += d)
    for (double xx = left_face_x(c, yy) + 0.5 * d; xx < right_face_x(c, yy) - 0.4 * d; xx += d) x.push_back(xx), y.push_back(yy);
  const double v = 0.05 * d;
  auto in_band = [&](double xx, double yy) { return l.distance(xx, yy) < 3 * d || r.distance(xx, yy) < 3 * d; };
  WallBandFlux band, vertical;
  band.begin(W, d, H, 40);
  band.set_walls(l, r);
  vertical.begin(W, d, H, 40);  // the same motion read with vertical walls at 0 and W
  for (long cyc = 0; cyc < 40; ++cyc) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double dy = in_band(x[i], y[i]) ? -v * (1 + 0.01 * static_cast<double>((i * 7 + cyc) % 5)) : 0.0;
      band.add(cyc, x[i], y[i], dy), vertical.add(cyc, x[i], y[i], dy);
    }
    band.end_cycle(cyc), vertical.end_cycle(cyc);
  }
  EXPECT_EQ(band.reading(0).direction, "down");
  EXPECT_EQ(band.reading(1).direction, "down");
  // Every particle of the leaning band moves: its mean relative displacement is -v less the row
  // mean (the band's share of the row); the vertical band at x < 3 d misses most of it up high.
  EXPECT_LT(band.reading(0).dy_rel.value, -0.6 * v);
  EXPECT_GT(vertical.reading(0).dy_rel.value, 0.8 * band.reading(0).dy_rel.value);
}

TEST(ObserveWallBand, UniformCompactionIsNotADirection) {
  int called = 0;
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0, 0.02 * d);
    WallBandFlux band = run_band(60, seed, [&](double, double y, long) { return -0.01 * d * (y / H) + noise(rng); });
    called += band.reading(0).direction != "none";
    called += band.reading(1).direction != "none";
  }
  EXPECT_LE(called, 4);  // 5 % of 80 readings
}

TEST(ObserveWallBand, RattlingAboutFixedHomesCallsAtMostFivePercent) {
  // Positions rattle about fixed homes (iid per cycle): one-cycle displacements are differences of
  // consecutive rattles, the way a jammed bed's grains move.
  int called = 0;
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    std::vector<double> hx, hy;
    test::lattice(W, H, d, seed, hx, hy);
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0, 0.05 * d);
    const int cycles = 60;
    std::vector<double> prev(hx.size());
    for (double& p : prev) p = n(rng);
    WallBandFlux band;
    band.begin(W, d, H, cycles);
    for (long c = 0; c < cycles; ++c) {
      for (std::size_t i = 0; i < hx.size(); ++i) {
        const double next = n(rng);
        band.add(c, hx[i], hy[i] + prev[i], next - prev[i]);
        prev[i] = next;
      }
      band.end_cycle(c);
    }
    called += band.reading(0).direction != "none";
    called += band.reading(1).direction != "none";
  }
  EXPECT_LE(called, 4);
}

TEST(ObserveWallBand, RandomWalkCoverageIsNearNinetyFivePercent) {
  // Independent displacements each cycle: the block interval is exact, so it calls a direction in
  // about 5 % of readings (binomial spread on 200 readings: at most 16, at least 1).
  int called = 0;
  for (std::uint32_t seed = 1; seed <= 100; ++seed) {
    std::mt19937 rng(1000 + seed);
    std::normal_distribution<double> noise(0, 0.05 * d);
    WallBandFlux band = run_band(60, seed, [&](double, double, long) { return noise(rng); });
    called += band.reading(0).direction != "none";
    called += band.reading(1).direction != "none";
  }
  EXPECT_LE(called, 16);
  EXPECT_GE(called, 1);
}

TEST(ObserveWallBand, CyclesNeverClosedDoNotCount) {
  WallBandFlux band;
  band.begin(W, d, H, 10);
  for (long c = 0; c < 4; ++c) {
    band.add(c, 1 * d, 10 * d, -0.1 * d);
    band.add(c, 25 * d, 10 * d, 0.0);
    band.end_cycle(c);
  }
  const WallBandFlux::Reading r = band.reading(0);
  EXPECT_EQ(r.dy_rel.samples, 4);
  EXPECT_NEAR(r.dy_rel.value, -0.05 * d, 1e-15);  // relative to the row mean -0.05 d
  EXPECT_EQ(band.reading(1).particles.value, 0);
}

}  // namespace
}  // namespace shaker
