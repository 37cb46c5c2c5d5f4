#pragma once
// The fastest normal modes a disc can have with several contacts at once, for the stable time
// step: one contact's modes are not the fastest. Three configurations of equal discs (the lightest
// of the bed, d_min), each an exact linear normal-mode analysis of translations and rotations with
// every contact a normal spring k_n and a tangential spring k_t at the contact point:
//   - a wall-disc-disc-wall chain (normal: omega^2 = (k_w + 2 k_p) / m, sqrt 2 faster than a pair
//     when k_w = 2 k_p, as in Table 1);
//   - a periodic hexagonal packing (normal: omega^2 = 6 k_p / m; with friction the discs' common
//     rotation, which a triangular packing cannot gear away, 12 k_t R^2 / I);
//   - a hexagonal packing on a floor (the bottom row also against the wall law).
// Damping is left out here (contact_law.cpp applies the dashpot's factor to the bound).

#include <Eigen/Dense>

namespace shaker {

struct ClusterSprings {
  double k_n = 0;  ///< N/m
  double k_t = 0;  ///< N/m; 0 when the law has no tangential spring force (frictionless, mu = 0, viscous)
};

struct ClusterModes {
  double chain = 0;       ///< largest omega (rad/s) of the wall-disc-disc-wall chain
  double packing = 0;     ///< of the periodic hexagonal packing
  double floor_slab = 0;  ///< of the hexagonal packing on a floor
};

/// Discs of diameter d (m), mass m (kg), moment of inertia I (kg m^2).
ClusterModes cluster_modes(const ClusterSprings& pair, const ClusterSprings& wall, double d, double m, double I);

/// Largest omega of M^-1 K for a stiffness K and a diagonal mass (or inertia) per degree of freedom.
double largest_mode(const Eigen::MatrixXd& K, const Eigen::VectorXd& mass);

}  // namespace shaker
