#include "contact/cluster_modes.h"

#include <cmath>
#include <vector>

namespace shaker {
namespace {

// Degrees of freedom per disc: x, y, theta.
struct Springs {
  Eigen::MatrixXd K;
  explicit Springs(int discs) : K(Eigen::MatrixXd::Zero(3 * discs, 3 * discs)) {}
  void add(const Eigen::VectorXd& g, double k) { K += k * g * g.transpose(); }
  // A contact of discs i and j, n the unit normal from i to j, t = z x n: the normal spring
  // stretches with n.(u_j - u_i); the tangential spring with the slip of the contact point,
  // t.(u_j - u_i) - R theta_i - R theta_j.
  void pair(int i, int j, double nx, double ny, double R, const ClusterSprings& s) {
    const int n = static_cast<int>(K.rows());
    Eigen::VectorXd gn = Eigen::VectorXd::Zero(n), gt = Eigen::VectorXd::Zero(n);
    const double tx = -ny, ty = nx;
    gn(3 * i) = -nx, gn(3 * i + 1) = -ny, gn(3 * j) = nx, gn(3 * j + 1) = ny;
    gt(3 * i) = -tx, gt(3 * i + 1) = -ty, gt(3 * j) = tx, gt(3 * j + 1) = ty;
    gt(3 * i + 2) = -R, gt(3 * j + 2) = -R;
    add(gn, s.k_n), add(gt, s.k_t);
  }
  // A disc i against a fixed wall in the direction (nx, ny) from the disc's centre.
  void wall(int i, double nx, double ny, double R, const ClusterSprings& s) {
    const int n = static_cast<int>(K.rows());
    Eigen::VectorXd gn = Eigen::VectorXd::Zero(n), gt = Eigen::VectorXd::Zero(n);
    gn(3 * i) = nx, gn(3 * i + 1) = ny;
    gt(3 * i) = -ny, gt(3 * i + 1) = nx, gt(3 * i + 2) = R;
    add(gn, s.k_n), add(gt, s.k_t);
  }
};

Eigen::VectorXd masses(int discs, double m, double I) {
  Eigen::VectorXd v(3 * discs);
  for (int i = 0; i < discs; ++i) v(3 * i) = m, v(3 * i + 1) = m, v(3 * i + 2) = I;
  return v;
}

// A hexagonal packing of nx x ny discs, periodic in x (and in y unless `floor`); rows offset by half
// a pitch. Even nx and ny hold the lattice's zone-boundary modes (the fastest of the normal springs).
Springs hexagonal(int nx, int ny, bool floor, double R, const ClusterSprings& pair, const ClusterSprings& wall) {
  Springs s(nx * ny);
  auto id = [&](int c, int r) { return ((r % ny + ny) % ny) * nx + ((c % nx) + nx) % nx; };
  const double h = std::sqrt(3.0) / 2;
  for (int r = 0; r < ny; ++r)
    for (int c = 0; c < nx; ++c) {
      s.pair(id(c, r), id(c + 1, r), 1, 0, R, pair);  // along the row
      if (floor && r == ny - 1) continue;             // the top row of a slab has nothing above
      // Up-right and up-left neighbours: an even row's are (c, r+1) and (c-1, r+1), an odd row's
      // (c+1, r+1) and (c, r+1).
      const int right = r % 2 == 0 ? c : c + 1, left = right - 1;
      s.pair(id(c, r), id(right, r + 1), 0.5, h, R, pair);
      s.pair(id(c, r), id(left, r + 1), -0.5, h, R, pair);
    }
  if (floor)
    for (int c = 0; c < nx; ++c) s.wall(id(c, 0), 0, -1, R, wall);
  return s;
}

}  // namespace

double largest_mode(const Eigen::MatrixXd& K, const Eigen::VectorXd& mass) {
  const Eigen::VectorXd w = mass.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd A = w.asDiagonal() * K * w.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A, Eigen::EigenvaluesOnly);
  const double top = es.eigenvalues().maxCoeff();
  return top > 0 ? std::sqrt(top) : 0;
}

ClusterModes cluster_modes(const ClusterSprings& pair, const ClusterSprings& wall, double d, double m, double I) {
  const double R = 0.5 * d;
  ClusterModes out;
  Springs chain(2);
  chain.wall(0, -1, 0, R, wall);
  chain.pair(0, 1, 1, 0, R, pair);
  chain.wall(1, 1, 0, R, wall);
  out.chain = largest_mode(chain.K, masses(2, m, I));
  out.packing = largest_mode(hexagonal(6, 6, false, R, pair, wall).K, masses(36, m, I));
  out.floor_slab = largest_mode(hexagonal(6, 4, true, R, pair, wall).K, masses(24, m, I));
  return out;
}

}  // namespace shaker
