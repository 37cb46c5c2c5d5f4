// Oblique wall impacts and rolling of a solid sphere against the closed forms of the
// spring + Coulomb slider (shared/notes/contact-mechanics.md).

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "contact/contact_law.h"
#include "native_backend/native_backend.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

constexpr double kD = 1e-3, kR = 0.5e-3;

struct Oblique {
  double beta = 0;        ///< -u_t'/u_t0, u_t = slip of the contact point along x
  double spin_change = 0; ///< omega' - omega0 (rad/s)
};

/// A sphere hits the floor with normal speed vn and contact-point slip ut0 (no spin), no gravity.
Oblique oblique_impact(double vn, double ut0, double dt_fraction, double kt_over_kn) {
  auto spec = test::single_particle_on_floor(kD, kR + 0.3 * vn * 1e-6, ut0, -vn, 0);
  spec["materials"]["particle_wall"]["k_t"] = kt_over_kn * 10580;
  spec["time_step"] = {{"fraction_of_contact_time", dt_fraction}};
  auto b = create_native_backend(parse_scene(spec), 1);
  ParticleState st;
  bool touched = false;
  for (int k = 0; k < 1000000; ++k) {
    b->step();
    b->read_state(st);
    bool in = st.y[0] < kR;
    if (in) touched = true;
    if (touched && !in) break;
  }
  b->step();
  b->read_state(st);
  // Slip of the contact point (bottom of the sphere) relative to the floor: vx + omega R.
  double ut1 = st.vx[0] + st.omega[0] * kR;
  return {-ut1 / ut0, st.omega[0]};
}

TEST(NativeObliqueImpact, GrossSlidingMatchesCoulombImpulseIndependentOfStiffness) {
  // Compressive impulse ratio (1 + e_c) of the mean wall contact with the tensile tail allowed.
  const double e_c = 0.8081556;
  const double vn = 0.1, mu = 1.0;
  for (double ratio : {10.0, 20.0}) {
    double ut0 = ratio * vn;
    double beta_expected = -1 + 3.5 * mu * (1 + e_c) * vn / ut0;
    double spin_expected = -2.5 * mu * (1 + e_c) * vn / kR;  // friction spins the sphere backwards
    for (double kt : {1.0, 2.0 / 7.0}) {
      Oblique o = oblique_impact(vn, ut0, 1.0 / 100, kt);
      std::printf("  sliding u_t0/v_n = %g, k_t/k_n = %.3g: beta = %.4f (closed form %.4f), spin %.2f (%.2f)\n", ratio,
                  kt, o.beta, beta_expected, o.spin_change, spin_expected);
      EXPECT_NEAR(o.beta, beta_expected, 0.01) << "u_t0/v_n = " << ratio << ", k_t/k_n = " << kt;
      EXPECT_NEAR(o.spin_change / spin_expected, 1.0, 0.01);
    }
  }
}

TEST(NativeObliqueImpact, StickingWithMatchedTangentialFrequencyReversesNothing) {
  // k_t = 2/7 k_n: the tangential-rotational mode rings at the normal frequency, so the spring
  // completes half a swing in t_c and the slip comes back reversed: beta = -cos(pi) = +1.
  Oblique o = oblique_impact(0.1, 0.05, 1.0 / 200, 2.0 / 7.0);
  std::printf("  sticking u_t0/v_n = 0.5, k_t = 2/7 k_n: beta = %.4f\n", o.beta);
  EXPECT_NEAR(o.beta, 0.99, 0.02);
}

TEST(NativeRolling, SlidingSphereEndsRollingAtFiveSeventhsOfItsSpeed) {
  const double v0 = 0.05;
  // Resting on the floor at its static overlap, under gravity, launched sliding without spin.
  auto spec = test::single_particle_on_floor(kD, kR, v0, 0, 0, 9.81);
  spec["time_step"] = {{"fraction_of_contact_time", 0.1}};
  auto b = create_native_backend(parse_scene(spec), 1);
  ParticleState st;
  // Sliding lasts 2 v0 / (7 mu g) ~ 1.5 ms; run 20 ms. The paper's tangential spring has no
  // damping, so after sticking it keeps ringing with a tiny amplitude: average over the last 5 ms.
  const int total = static_cast<int>(0.02 / b->dt()), tail = static_cast<int>(0.005 / b->dt());
  double vx = 0, w = 0;
  for (int k = 0; k < total; ++k) {
    b->step();
    if (k >= total - tail) {
      b->read_state(st);
      vx += st.vx[0] / tail, w += st.omega[0] / tail;
    }
  }
  EXPECT_NEAR(vx / v0, 5.0 / 7.0, 0.002);
  EXPECT_NEAR(w * kR / vx, -1.0, 0.002);  // rolling: v = -omega R (clockwise)
}

TEST(NativeRestingContact, OverlapUnderOwnWeightIsWeightOverStiffness) {
  auto spec = test::single_particle_on_floor(kD, kR, 0, 0, 0, 9.81);
  auto b = create_native_backend(parse_scene(spec), 1);
  ParticleState st;
  for (int k = 0; k < static_cast<int>(0.02 / b->dt()); ++k) b->step();  // the dashpot damps the ringing
  b->read_state(st);
  double expected = st.m[0] * 9.81 / 10580;
  EXPECT_NEAR((kR - st.y[0]) / expected, 1.0, 1e-3);
}

}  // namespace
}  // namespace shaker
