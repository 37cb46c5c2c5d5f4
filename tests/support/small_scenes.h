#pragma once
// Small verification scenes shared by the backend tests (SI units, Table 1 materials unless stated).

#include <nlohmann/json.hpp>

namespace shaker::test {

/// Table 1's particle-particle and particle-wall materials.
nlohmann::json table1_materials();

/// A single particle of diameter d above a floor (floor only, no side walls), no gravity by default.
nlohmann::json single_particle_on_floor(double d, double y, double vx, double vy, double omega, double gravity = 0);

/// Two particles approaching head-on along x in free space.
nlohmann::json two_particle_collision(double d1, double d2, double v_rel, double gap);

}  // namespace shaker::test
