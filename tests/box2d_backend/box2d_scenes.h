#pragma once
// Small scenes and stepping helpers for the Box2D backend tests. Specs are written as JSON, as a
// user would, and parsed with the real reader, so the tests exercise the same path as the CLI.

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

#include <nlohmann/json.hpp>

#include "backend/backend.h"
#include "box2d_backend/box2d_backend.h"
#include "scene/scene_json.h"

namespace shaker::test::b2d {

using nlohmann::json;

inline constexpr double kD = 1e-3;        // mean diameter (m)
inline constexpr double kRho = 2500;      // kg/m^3
inline constexpr double kG = 9.81;        // m/s^2

inline double disc_mass(double d = kD) { return kRho * std::numbers::pi / 6 * d * d * d; }

/// Materials given as restitution (the Box2D backend does not need k_n; the reader requires it).
inline json materials(double e_pp, double mu_pp, double e_pw, double mu_pw) {
  return {{"particle_particle", {{"k_n", 5289}, {"restitution", e_pp}, {"mu", mu_pp}}},
          {"particle_wall", {{"k_n", 10580}, {"restitution", e_pw}, {"mu", mu_pw}}}};
}

/// One disc of diameter kD at (x, y) with velocity (vx, vy), in a container of the given walls.
inline json one_disc(double x, double y, double vx, double vy, double e, double mu, json walls,
                     double width = 10 * kD) {
  return {{"particles", {{"list", json::array({{{"x", x}, {"y", y}, {"d", kD}, {"vx", vx}, {"vy", vy}}})},
                         {"density", kRho}}},
          {"container", {{"width", width}, {"walls", walls}}},
          {"materials", materials(e, mu, e, mu)},
          {"backend", "box2d"}};
}

/// A poured bed of `count` discs, d in [0.9, 1.1] mm, in a box width_over_d wide.
inline json bed(int count, double width_over_d, double e, double mu_pp, double mu_pw) {
  return {{"particles", {{"count", count}, {"diameter", {{"min", 0.9e-3}, {"max", 1.1e-3}}}, {"density", kRho}}},
          {"container", {{"width_over_d", width_over_d}, {"wall_height_over_d", 100}}},
          {"materials", materials(e, mu_pp, e, mu_pw)},
          {"backend", "box2d"}};
}

inline std::unique_ptr<Backend> make_backend(const json& spec) {
  return create_box2d_backend(parse_scene(spec), 1);
}

/// Steps `n` times; stops early (and returns false) on a numerical failure.
inline bool run_steps(Backend& b, long n, const std::function<void()>& after_step = {}) {
  for (long i = 0; i < n; ++i) {
    b.step();
    if (b.failure()) return false;
    if (after_step) after_step();
  }
  return true;
}

inline long steps_for(const Backend& b, double seconds) { return std::lround(seconds / b.dt()); }

}  // namespace shaker::test::b2d
