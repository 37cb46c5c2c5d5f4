#include "support/small_scenes.h"

namespace shaker::test {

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

}  // namespace shaker::test
