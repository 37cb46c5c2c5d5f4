// The multi-contact modes of the stable-step analysis against their closed forms: the chain's
// normal mode (k_w + 2 k_p) / m, the hexagonal lattice's zone-boundary mode 6 k / m, one pair's
// tangential-rotational mode (1 + m R^2 / I) k_t / m_eff, and the packing's common rotation
// 12 k_t R^2 / I.

#include <cmath>

#include <gtest/gtest.h>

#include "contact/cluster_modes.h"

namespace shaker {
namespace {

const double d = 1e-3, m = 2500 * M_PI * d * d * d / 6, I = m * d * d / 10, R = d / 2;

TEST(ClusterModes, TheChainsNormalModeIsKwPlusTwoKpOverM) {
  const ClusterModes c = cluster_modes({5289, 0}, {10580, 0}, d, m, I);
  EXPECT_NEAR(c.chain, std::sqrt((10580 + 2 * 5289) / m), 1e-9 * c.chain);
  // sqrt 2 faster than one pair (omega^2 = k_p / (m / 2)) when k_w = 2 k_p.
  EXPECT_NEAR(c.chain / std::sqrt(2 * 5289 / m), std::sqrt(2.0), 1e-3);
}

TEST(ClusterModes, TheHexagonalLatticesFastestNormalModeIsSixKOverM) {
  const ClusterModes c = cluster_modes({5289, 0}, {10580, 0}, d, m, I);
  EXPECT_NEAR(c.packing, std::sqrt(6 * 5289 / m), 1e-9 * c.packing);
}

TEST(ClusterModes, OnePairsTangentialRotationalModeIsTheSingleContactFormula) {
  // Two discs, one contact, tangential spring only: omega^2 = (1 + m R^2 / I) k_t / (m / 2).
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6, 6);
  Eigen::VectorXd g(6);
  g << 0, -1, -R, 0, 1, -R;  // slip of the contact point of discs side by side along x
  K = 1000 * g * g.transpose();
  Eigen::VectorXd mass(6);
  mass << m, m, I, m, m, I;
  EXPECT_NEAR(largest_mode(K, mass), std::sqrt((1 + m * R * R / I) * 1000 / (m / 2)), 1e-9 * std::sqrt(1000 / m));
}

TEST(ClusterModes, FrictionMakesThePackingRotateFasterThanAnySingleContact) {
  const double kt = 5289;
  const ClusterModes c = cluster_modes({5289, kt}, {10580, 10580}, d, m, I);
  // Every disc turning the same way: each contact's slip is 2 R theta, three contacts a disc, so
  // omega^2 = 12 k_t R^2 / I; the lattice's fastest mode is at least that.
  EXPECT_GE(c.packing, std::sqrt(12 * kt * R * R / I) * (1 - 1e-9));
  EXPECT_GT(c.packing, std::sqrt(3.5 * kt / (m / 2)));  // faster than one pair's tangential mode
  EXPECT_GE(c.floor_slab, 0.9 * c.packing);
}

}  // namespace
}  // namespace shaker
