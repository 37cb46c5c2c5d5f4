// Elastic limit (nu = 0, mu = 0): velocity Verlet conserves the total energy of a 100-particle
// box up to a bounded oscillation of O(dt^2); no secular drift over ~10^4 collisions.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "contact/contact_law.h"
#include "native_backend/native_backend.h"
#include "scene/packing.h"
#include "scene/scene_json.h"
#include "support/small_scenes.h"

namespace shaker {
namespace {

constexpr double kKp = 5289, kKw = 10580, kW = 0.02, kG = 9.81;

nlohmann::json elastic_box(double dt_fraction) {
  Rng rng(7);
  nlohmann::json list = nlohmann::json::array();
  for (int i = 0; i < 100; ++i) {
    double x = 0.001 + (i % 10) * 0.002, y = 0.001 + (i / 10) * 0.002;
    list.push_back({{"x", x}, {"y", y}, {"d", rng.uniform(0.9e-3, 1.1e-3)},
                    {"vx", rng.uniform(-0.5, 0.5)}, {"vy", rng.uniform(-0.5, 0.5)}});
  }
  nlohmann::json m = {{"k_n", kKp}, {"nu_n", 0.0}, {"k_t", kKp}, {"mu", 0.0}};
  nlohmann::json mw = {{"k_n", kKw}, {"nu_n", 0.0}, {"k_t", kKw}, {"mu", 0.0}};
  return {{"particles", {{"list", list}, {"density", 2500}}},
          {"container", {{"width", kW}, {"wall_height", 1.0}}},
          {"materials", {{"particle_particle", m}, {"particle_wall", mw}}},
          {"gravity", kG},
          {"time_step", {{"fraction_of_contact_time", dt_fraction}}},
          {"run", {{"settle", false}, {"duration", 1.0}}}};
}

double total_energy(const ParticleState& s) {
  double e = 0;
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) {
    double r = s.d[i] / 2;
    e += 0.5 * s.m[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]) + s.m[i] * kG * s.y[i];
    for (double gap : {s.y[i] - r, s.x[i] - r, kW - s.x[i] - r})
      if (gap < 0) e += 0.5 * kKw * gap * gap;
    for (std::size_t j = i + 1; j < n; ++j) {
      double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j], delta = r + s.d[j] / 2 - std::sqrt(dx * dx + dy * dy);
      if (delta > 0) e += 0.5 * kKp * delta * delta;
    }
  }
  return e;
}

void check_energy(double dt_fraction, double tolerance) {
  Scene scene = parse_scene(elastic_box(dt_fraction));
  ResolvedContact law = resolve_contact(scene);
  auto b = create_native_backend(scene, 1);
  ParticleState st;
  b->read_state(st);
  const double e0 = total_energy(st);
  double worst = 0, contact_steps = 0, first_half = 0, second_half = 0;
  const double steps_per_contact = law.pp_mean.t_c / b->dt();
  long steps = 0, n_first = 0, n_second = 0;
  // Run until ~10^4 collisions (contact-steps / steps-per-contact).
  while (contact_steps / steps_per_contact < 1e4 && steps < 20000000) {
    b->step();
    ++steps;
    contact_steps += static_cast<double>(b->contact_count());
    if (steps % 500 == 0) {
      b->read_state(st);
      double rel = (total_energy(st) - e0) / e0;
      worst = std::max(worst, std::abs(rel));
      bool early = contact_steps / steps_per_contact < 5e3;
      (early ? first_half : second_half) += rel;
      (early ? n_first : n_second) += 1;
    }
  }
  std::printf("  dt = t_c * %.3g: %.0f collisions in %ld steps, max |dE/E0| = %.2e\n", dt_fraction,
              contact_steps / steps_per_contact, steps, worst);
  EXPECT_GE(contact_steps / steps_per_contact, 1e4);
  EXPECT_LT(worst, tolerance);
  // No secular trend: the mean error of the second 5000 collisions is not worse than the first's
  // by more than a quarter of the tolerance.
  ASSERT_GT(n_first, 0);
  ASSERT_GT(n_second, 0);
  EXPECT_LT(std::abs(second_half / n_second - first_half / n_first), 0.25 * tolerance);
}

TEST(NativeElasticLimit, EnergyDriftBelowTwoPercentAtPaperStep) { check_energy(0.1, 0.02); }
TEST(NativeElasticLimit, EnergyDriftBelowPointTwoPercentAtFineStep) { check_energy(0.02, 0.002); }

}  // namespace
}  // namespace shaker
