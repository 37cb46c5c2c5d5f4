#include "support/small_scenes.h"

#include <cmath>

#include "scene/packing.h"
#include "scene/scene_json.h"
#include "util/spec_error.h"

namespace shaker::test {

std::string spec_error_of(const nlohmann::json& spec) {
  try {
    parse_scene(spec);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

nlohmann::json table1_materials() {
  return {{"particle_particle", {{"k_n", 5289}, {"nu_n", 8.337e-3}, {"k_t", 5289}, {"mu", 1.0}}},
          {"particle_wall", {{"k_n", 10580}, {"nu_n", 1.667e-2}, {"k_t", 10580}, {"mu", 1.0}}}};
}

nlohmann::json single_particle_on_floor(double d, double y, double vx, double vy, double omega, double gravity) {
  return {{"particles", {{"list", {{{"x", 0.005}, {"y", y}, {"d", d}, {"vx", vx}, {"vy", vy}, {"omega", omega}}}},
                         {"density", 2500}}},
          {"container", {{"width", 0.01}, {"walls", {"floor"}}}},
          {"materials", table1_materials()},
          {"gravity", gravity},
          {"run", {{"settle", false}, {"duration", 1e-3}}}};
}

nlohmann::json two_particle_collision(double d1, double d2, double v_rel, double gap) {
  double x1 = 0, x2 = 0.5 * (d1 + d2) + gap;
  return {{"particles", {{"list", {{{"x", x1}, {"y", 0}, {"d", d1}, {"vx", 0.5 * v_rel}},
                                   {{"x", x2}, {"y", 0}, {"d", d2}, {"vx", -0.5 * v_rel}}}},
                         {"density", 2500}}},
          {"materials", table1_materials()},
          {"gravity", 0},
          {"run", {{"duration", 1e-3}}}};
}

nlohmann::json small_shaken_bed(int count, double width_over_d) {
  return {{"particles", {{"count", count}, {"diameter", {{"min", 0.9e-3}, {"max", 1.1e-3}}}, {"density", 2500}}},
          {"container", {{"width_over_d", width_over_d}, {"wall_height_over_d", 100}}},
          {"vibration", {{"frequency", 20}, {"amplitude_over_d", 1.0}}},
          {"materials", table1_materials()},
          {"time_step", {{"dt", 3.504e-6}}},
          {"run", {{"warmup_cycles", 1}, {"measure_cycles", 1}}}};
}

nlohmann::json compressed_lattice(unsigned seed, bool random_vx) {
  Rng rng(seed);
  nlohmann::json list = nlohmann::json::array();
  const double pitch = 0.995e-3;
  for (int i = 0; i < 400; ++i) {
    const int row = i / 20, col = i % 20;
    nlohmann::json p = {{"x", (col + 0.75 + 0.5 * (row % 2)) * pitch},
                        {"y", (row * std::sqrt(3.0) / 2 + 0.55) * pitch},
                        {"d", rng.uniform(0.9e-3, 1.1e-3)}};
    if (random_vx) p["vx"] = rng.uniform(-0.02, 0.02);
    list.push_back(p);
  }
  return {{"particles", {{"list", list}, {"density", 2500}}},
          {"container", {{"width", 21.5 * pitch}, {"wall_height", 0.1}}},
          {"vibration", {{"frequency", 20}, {"amplitude_over_d", 1.0}}},
          {"materials", table1_materials()},
          {"time_step", {{"dt", 3.504e-6}}},
          {"run", {{"settle", false}, {"warmup_cycles", 1}, {"measure_cycles", 1}}}};
}

}  // namespace shaker::test
