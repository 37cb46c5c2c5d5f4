// check_guards on hand-made states: each guard fires with its kind and particle (the vectorised
// screen must hand every failing state to the detailed checks), and a healthy state passes.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "native_backend/runtime_guard.h"

namespace shaker::native {
namespace {

constexpr double kR = 0.5e-3;  // m

/// A row of n particles at rest on the floor of a 20 mm wide box, 0.2 mm apart (no contact).
struct Bed {
  ParticleArrays p;
  NeighbourList nl{0.4e-3, true};
  WallGeometry g;
  GuardLimits lim;
  std::vector<std::int32_t> id;
  explicit Bed(std::size_t n) {
    p.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      p.x[i] = 1e-3 + static_cast<double>(i) * 1.2e-3, p.y[i] = kR, p.r[i] = kR;
      p.m[i] = 1e-6, p.inv_m[i] = 1e6, p.inv_I[i] = 1e13;
      id.push_back(static_cast<std::int32_t>(100 + i));
    }
    g.floor = g.left = g.right = true;
    g.width = 20e-3, g.top = 50e-3;
    lim.max_overlap_fraction = 0.1, lim.energy_scale = 1e-6, lim.ke_factor = 100, lim.dt = 1e-5;
  }
  std::optional<NumericalFailure> check() {
    EXPECT_TRUE(nl.build(p.x, p.y, p.r));
    return check_guards(p, nl, g, lim, 64, id);
  }
};

TEST(RuntimeGuard, AHealthyBedPasses) {
  Bed b(12);
  EXPECT_FALSE(b.check().has_value());
}

TEST(RuntimeGuard, ANonFiniteVelocityIsNamedWithItsSpawnId) {
  Bed b(12);
  b.p.w[7] = NAN;
  auto f = b.check();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, "nan");
  EXPECT_EQ(f->particle, 107);
}

TEST(RuntimeGuard, AParticleBelowTheFloorEscapes) {
  Bed b(12);
  b.p.y[3] = -2 * kR;
  auto f = b.check();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, "escape");
  EXPECT_EQ(f->particle, 103);
}

TEST(RuntimeGuard, AParticleTravellingMoreThanAQuarterDiameterPerStepIsStopped) {
  Bed b(12);
  b.lim.energy_scale = 1.0;               // J: not the energy guard
  b.p.vy[5] = 0.26 * 2 * kR / b.lim.dt;  // 0.26 d per step
  auto f = b.check();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, "speed");
  EXPECT_EQ(f->particle, 105);
  b.p.vy[5] = 0.24 * 2 * kR / b.lim.dt;
  EXPECT_FALSE(b.check().has_value());
}

TEST(RuntimeGuard, APairOverlapAboveTheLimitIsStoppedAndOneBelowIsNot) {
  Bed b(12);
  b.p.x[9] = b.p.x[8] + 2 * kR * (1 - 0.11);  // overlap 0.11 d
  auto f = b.check();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, "overlap");
  EXPECT_NEAR(f->value, 0.11, 1e-9);
  b.p.x[9] = b.p.x[8] + 2 * kR * (1 - 0.09);
  EXPECT_FALSE(b.check().has_value());
}

TEST(RuntimeGuard, AWallOverlapAboveTheLimitIsStopped) {
  Bed b(12);
  b.p.x[11] = b.g.width - kR * (1 - 2 * 0.12);  // 0.12 d into the right wall
  auto f = b.check();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, "overlap");
  EXPECT_NEAR(f->value, 0.12, 1e-9);
}

TEST(RuntimeGuard, KineticEnergyAboveTheFactorTimesTheScaleIsStopped) {
  Bed b(12);
  // 1/2 m v^2 = 2e-4 J > 100 x 1e-6 J, at a speed the travel guard allows (0.02 d per step).
  b.p.m[4] = 1.0, b.p.vx[4] = 0.02, b.lim.ke_factor = 1e-4 / b.lim.energy_scale;
  auto f = b.check();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, "energy");
}

}  // namespace
}  // namespace shaker::native

namespace shaker::native {
namespace {

/// The listed pairs that overlap (d^2 < the list's (r_i + r_j)^2), as a force pass finds them.
struct Touching {
  std::vector<std::int32_t> i, j;
  std::vector<double> dx, dy;
  explicit Touching(const Bed& b) {
    for (std::size_t k = 0; k < b.nl.partner().size(); ++k) {
      const std::int32_t a = b.nl.owner()[k], c = b.nl.partner()[k];
      const double x = b.p.x[a] - b.p.x[c], y = b.p.y[a] - b.p.y[c];
      if (x * x + y * y < b.nl.touch_distance2()[k]) i.push_back(a), j.push_back(c), dx.push_back(x), dy.push_back(y);
    }
  }
  TouchingSeparations view() const { return {i.data(), j.data(), dx.data(), dy.data(), i.size()}; }
};

TEST(RuntimeGuardTouchingScreen, ThePairsThatOverlapGiveTheWholeListsLargestOverlap) {
  Bed b(12);
  // Overlaps of 2 %, 5 % and 9 % d, and near misses 1e-6 d apart.
  b.p.x[3] = b.p.x[2] + 2 * kR * (1 - 0.02);
  b.p.x[6] = b.p.x[5] + 2 * kR * (1 - 0.05);
  b.p.x[10] = b.p.x[9] + 2 * kR * (1 - 0.09);
  b.p.x[8] = b.p.x[7] + 2 * kR * (1 + 1e-6);
  ASSERT_TRUE(b.nl.build(b.p.x, b.p.y, b.p.r));
  const Touching t(b);
  ASSERT_EQ(t.i.size(), 3u);
  const TouchingSeparations v = t.view();
  const GuardScreen whole = screen_guards(b.p, b.nl, b.g, b.lim, 0, b.p.size());
  const GuardScreen touching = screen_guards(b.p, b.nl, b.g, b.lim, 0, b.p.size(), &v);
  EXPECT_NEAR(whole.worst, 0.09, 1e-9);
  EXPECT_EQ(touching.worst, whole.worst);
  EXPECT_EQ(touching.ke, whole.ke);
  EXPECT_EQ(touching.flagged, whole.flagged);
  // Above the limit the failure is found from the touching pairs too.
  b.p.x[10] = b.p.x[9] + 2 * kR * (1 - 0.11);
  const Touching t2(b);
  const TouchingSeparations v2 = t2.view();
  auto f = check_guards(b.p, b.nl, b.g, b.lim, 64, b.id, &v2);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, "overlap");
}

TEST(RuntimeGuardTouchingScreen, ALimitBelowTheRoundingBoundScreensTheWholeList) {
  Bed b(12);
  b.p.x[3] = b.p.x[2] + 2 * kR * (1 - 1e-6);  // overlap 1e-6 d
  ASSERT_TRUE(b.nl.build(b.p.x, b.p.y, b.p.r));
  const TouchingSeparations none;  // a touching list that (wrongly) holds nothing: which one is read shows
  b.lim.max_overlap_fraction = 0.1;
  EXPECT_EQ(screen_guards(b.p, b.nl, b.g, b.lim, 0, b.p.size(), &none).worst, 0);
  b.lim.max_overlap_fraction = kOverlapLimitForTouchingScreen / 2;
  EXPECT_NEAR(screen_guards(b.p, b.nl, b.g, b.lim, 0, b.p.size(), &none).worst, 1e-6, 1e-9);
  auto f = check_guards(b.p, b.nl, b.g, b.lim, 64, b.id, &none);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, "overlap");
}

}  // namespace
}  // namespace shaker::native
