// Box2D's tolerances are per length unit, so the scaling must not change the physics: free flight
// and a single bounce agree (in SI) for length units 0.5, 1 and 2 mm.

#include <cmath>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>

#include "box2d_scenes.h"

namespace shaker::test::b2d {
namespace {

struct Trajectory {
  double h = 0;                 // the float step Box2D used (s)
  std::vector<double> x, y, vy, omega;
};

Trajectory drop(double length_unit, double seconds) {
  json spec = one_disc(5 * kD, 5 * kD, 0.02, 0, 0.8, 0.5, {"floor"}, 20 * kD);
  spec["particles"]["list"][0]["omega"] = 10.0;
  spec["box2d"] = {{"length_unit", length_unit}};
  auto b = make_backend(spec);
  Trajectory t;
  t.h = static_cast<double>(static_cast<float>(b->dt()));
  ParticleState s;
  run_steps(*b, steps_for(*b, seconds), [&] {
    b->read_state(s);
    t.x.push_back(s.x[0]), t.y.push_back(s.y[0]), t.vy.push_back(s.vy[0]), t.omega.push_back(s.omega[0]);
  });
  return t;
}

/// Index of the bounce step: vy turns from negative to positive.
std::size_t bounce_step(const Trajectory& t) {
  for (std::size_t i = 1; i < t.vy.size(); ++i)
    if (t.vy[i - 1] < 0 && t.vy[i] > 0) return i;
  return t.vy.size();
}

TEST(Box2DUnits, FreeFlightIsSymplecticEulerInEveryLengthUnit) {
  // Free fall from 5 mm lasts ~30 ms (1200 steps of 25 us); compare the first 1000 steps with the
  // exact semi-implicit Euler sequence v_n = -n g h, y_n = y0 - g h^2 n (n + 1) / 2.
  for (double L : {0.5e-3, 1e-3, 2e-3}) {
    Trajectory t = drop(L, 0.025);
    double max_dy = 0, max_dx = 0, max_domega = 0;
    for (std::size_t i = 0; i < t.y.size(); ++i) {
      const double n = static_cast<double>(i + 1);
      const double y_exact = 5e-3 - kG * t.h * t.h * n * (n + 1) / 2, x_exact = 5e-3 + 0.02 * n * t.h;
      max_dy = std::max(max_dy, std::abs(t.y[i] - y_exact));
      max_dx = std::max(max_dx, std::abs(t.x[i] - x_exact));
      max_domega = std::max(max_domega, std::abs(t.omega[i] - 10.0));
    }
    std::cout << "[measured] L = " << L * 1e3 << " mm: max |y - exact| = " << max_dy << " m, |x - exact| = " << max_dx
              << " m, |omega - 10| = " << max_domega << " rad/s\n";
    // float32 positions of ~5 units accumulate ~1000 roundings of up to ulp/2 = 2.4e-7 units
    // (2.4e-10 m at 1 mm) in the same direction (x grows by the same 5e-4 units each step): <= 2.4e-7 m.
    EXPECT_LT(max_dy, 5e-7);
    EXPECT_LT(max_dx, 5e-7);
    EXPECT_EQ(max_domega, 0.0);
    // Units that differ by powers of two scale float arithmetic exactly: the SI trajectories agree
    // to the last bit while no length constant (slop, skin) is involved.
    Trajectory ref = drop(1e-3, 0.025);
    for (std::size_t i = 0; i < t.y.size(); ++i) {
      ASSERT_EQ(t.y[i], ref.y[i]) << "step " << i;
      ASSERT_EQ(t.x[i], ref.x[i]) << "step " << i;
    }
  }
}

TEST(Box2DUnits, SingleBounceIsTheSameInEveryLengthUnit) {
  Trajectory ref = drop(1e-3, 0.05);
  const std::size_t k_ref = bounce_step(ref);
  ASSERT_LT(k_ref, ref.vy.size());
  const double v_in = -ref.vy[k_ref - 1];
  for (double L : {0.5e-3, 2e-3}) {
    Trajectory t = drop(L, 0.05);
    const std::size_t k = bounce_step(t);
    ASSERT_EQ(k, k_ref) << "L = " << L;
    const double dv_in = std::abs(t.vy[k - 1] - ref.vy[k - 1]), dv_out = std::abs(t.vy[k] - ref.vy[k]);
    double max_dy_after = 0;
    for (std::size_t i = k; i < t.y.size(); ++i) max_dy_after = std::max(max_dy_after, std::abs(t.y[i] - ref.y[i]));
    std::cout << "[measured] L = " << L * 1e3 << " mm vs 1 mm: bounce step " << k << ", v_in " << v_in
              << " m/s, |dv_in| = " << dv_in << ", |dv_out| = " << dv_out << " m/s, max |dy| after bounce = "
              << max_dy_after << " m\n";
    EXPECT_LE(dv_in, 1e-6 * v_in);
    EXPECT_LE(dv_out, 1e-6 * v_in);
    // Slop and the CCD target are per length unit (2.5 / 5 / 10 um): the impact overlap (< v_in dt
    // = 7.4 um) exceeded them at 0.5 mm only, so position correction / CCD moved the disc there.
    // That decides where inside the impact step the disc is put, never the rebound velocity:
    // positions differ by less than one step of travel (measured 4.2 um at 0.5 mm, 0 at 2 mm).
    EXPECT_LT(max_dy_after, v_in * ref.h);
  }
}

}  // namespace
}  // namespace shaker::test::b2d
