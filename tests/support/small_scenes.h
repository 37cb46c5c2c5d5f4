#pragma once
// Small verification scenes shared by the backend tests (SI units, Table 1 materials unless stated).

#include <string>

#include <nlohmann/json.hpp>

namespace shaker::test {

/// Table 1's particle-particle and particle-wall materials.
nlohmann::json table1_materials();

/// A single particle of diameter d above a floor (floor only, no side walls), no gravity by default.
nlohmann::json single_particle_on_floor(double d, double y, double vx, double vy, double omega, double gravity = 0);

/// Two particles approaching head-on along x in free space.
nlohmann::json two_particle_collision(double d1, double d2, double v_rel, double gap);

/// A small bed of `count` particles (0.9-1.1 mm) poured into a container `width_over_d` wide and
/// shaken at 20 Hz, a = d (Table 1 materials, dt = 3.504 us): the threads' and the deferred
/// kick's tests. A test adds its own "native" settings.
nlohmann::json small_shaken_bed(int count, double width_over_d);

/// The loader's message for `spec` (parse_scene's SpecError), or "" when it loads.
std::string spec_error_of(const nlohmann::json& spec);

/// 400 particles on a compressed triangular lattice (pitch 0.995 d_mean, diameters 0.9-1.1 mm
/// drawn with Rng(seed), and with `random_vx` a horizontal velocity in +-0.02 m/s each): every
/// particle touches its neighbours from the first step. No settling.
nlohmann::json compressed_lattice(unsigned seed, bool random_vx);

}  // namespace shaker::test
