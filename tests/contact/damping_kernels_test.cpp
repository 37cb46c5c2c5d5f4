// The normal and damping kernels against closed forms: a linear spring with the constant dashpot
// gives e = exp(-pi zeta / sqrt(1 - zeta^2)) and t_c = pi / (omega_0 sqrt(1 - zeta^2)) (the
// tensile tail allowed); a Hertzian spring with the Hertz dashpot gives a restitution that does not
// depend on the impact speed. The impacts are integrated here, by velocity Verlet on the kernels
// themselves, and by the calibration's RK4 (simulate_normal_impact), which calls the same kernels.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "contact/contact_law.h"
#include "contact/contact_model.h"
#include "contact/normal_force.h"

namespace shaker {
namespace {

/// A normal impact at v0 on m_eff: velocity Verlet with the dashpot at the half-step velocity (as
/// the native backend), until the overlap returns to zero. Returns (e, t_c).
template <NormalModel N, DampingModel D>
std::pair<double, double> verlet_impact(const PairLaw& law, double m_eff, double v0, double dt) {
  double delta = 0, rate = v0, t = 0;  // rate = d(delta)/dt
  double f = normal_force<N, D, false>(delta, rate, law);
  for (long i = 0; i < 100000000; ++i) {
    const double half = rate - 0.5 * dt * f / m_eff;
    const double next = delta + dt * half;
    if (next < 0) {  // the end inside the step, linearly
      const double s = delta / (delta - next);
      return {half / v0 * -1, t + s * dt};
    }
    delta = next, t += dt;
    f = normal_force<N, D, false>(delta, half, law);
    rate = half - 0.5 * dt * f / m_eff;
  }
  return {NAN, NAN};
}

TEST(DampingKernels, ConstantDashpotWithLinearSpringGivesTheClosedFormRestitution) {
  const double m_eff = 6.545e-7, k = 5289;  // the paper's mean pair
  const double omega0 = std::sqrt(k / m_eff);
  const ContactModel model = find_contact_model("paper_linear", "/contact_model");
  for (double zeta : {0.02, 0.0708, 0.2, 0.5}) {
    SCOPED_TRACE(zeta);
    PairLaw law;
    law.k_n = k, law.nu_n = 2 * zeta * std::sqrt(k * m_eff);
    const double s = std::sqrt(1 - zeta * zeta);
    const double e = std::exp(-std::numbers::pi * zeta / s), t_c = std::numbers::pi / (omega0 * s);
    auto [e_verlet, tc_verlet] =
        verlet_impact<NormalModel::Linear, DampingModel::ConstantDashpot>(law, m_eff, 0.1, t_c / 20000);
    EXPECT_NEAR(e_verlet, e, 1e-3);
    EXPECT_NEAR(tc_verlet / t_c, 1.0, 1e-3);
    const ImpactFigures rk4 = simulate_normal_impact(model, law, m_eff, 0.1, false);
    EXPECT_NEAR(rk4.e, e, 1e-5);
    EXPECT_NEAR(rk4.t_c / t_c, 1.0, 1e-4);
    // And the library's closed form agrees.
    const LinearImpact closed = linear_impact(k, law.nu_n, m_eff, false);
    EXPECT_NEAR(closed.e, e, 1e-12);
  }
}

TEST(DampingKernels, HertzDashpotGivesASpeedIndependentRestitution) {
  const double m_eff = 6.545e-7;
  PairLaw law;
  law.k_n = 3.0e7;   // N/m^1.5
  law.nu_n = 1.0;    // N s/m^1.25
  const ContactModel model = find_contact_model("hertz_mindlin", "/contact_model");
  const ImpactFigures slow = simulate_normal_impact(model, law, m_eff, 0.05, false);
  const ImpactFigures fast = simulate_normal_impact(model, law, m_eff, 0.8, false);
  ASSERT_GT(slow.e, 0.3);
  ASSERT_LT(slow.e, 0.99);
  EXPECT_NEAR(fast.e, slow.e, 2e-3);                               // e does not depend on v0
  EXPECT_NEAR(fast.t_c / slow.t_c, std::pow(16.0, -0.2), 2e-3);    // t_c ~ v0^(-1/5)
  // The constant dashpot on the same Hertzian spring is not speed-independent: e rises with v0.
  const ContactModel constant = compose_contact_model("c", "", "hertz", "constant_dashpot", "none", "/c");
  PairLaw lin_damp = law;
  lin_damp.nu_n = 1.0 * std::pow(3e-7, 0.25);  // about the same damping at the slow impact's peak overlap
  const double e_slow = simulate_normal_impact(constant, lin_damp, m_eff, 0.05, false).e;
  const double e_fast = simulate_normal_impact(constant, lin_damp, m_eff, 0.8, false).e;
  EXPECT_GT(e_fast - e_slow, 0.02);
}

TEST(DampingKernels, KernelsEvaluateTheirFormulas) {
  PairLaw p;
  p.k_n = 2.0, p.nu_n = 3.0;
  const double delta = 1e-4, rate = 0.2;
  EXPECT_EQ((DampingKernel<DampingModel::ConstantDashpot>::dashpot(delta, rate, p)), 3.0 * rate);
  EXPECT_DOUBLE_EQ((DampingKernel<DampingModel::HertzDashpot>::dashpot(delta, rate, p)), 3.0 * 0.1 * rate);
  EXPECT_DOUBLE_EQ((NormalKernel<NormalModel::Hertz>::spring(delta, p)), 2.0 * 1e-6);
  // Repulsive while approaching, the pull at the end of the contact clamped only when asked.
  EXPECT_GT((normal_force<NormalModel::Linear, DampingModel::ConstantDashpot, false>(delta, rate, p)), 0);
  EXPECT_LT((normal_force<NormalModel::Linear, DampingModel::ConstantDashpot, false>(delta, -1.0, p)), 0);
  EXPECT_EQ((normal_force<NormalModel::Linear, DampingModel::ConstantDashpot, true>(delta, -1.0, p)), 0);
}

}  // namespace
}  // namespace shaker
