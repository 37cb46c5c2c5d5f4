// Normal impacts of the paper's linear spring-dashpot against the closed forms
// (shared/notes/contact-mechanics.md): restitution and contact time, over many contact-onset phases.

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

struct Impact {
  double e = 0, t_c = 0;
};

/// Runs one impact; `gap_fraction` in [0, 1) places the onset at that fraction of a step.
Impact run_impact(nlohmann::json spec, bool wall, double v, double dt_fraction, double gap_fraction) {
  spec["time_step"] = {{"fraction_of_contact_time", dt_fraction}};
  Scene s0 = parse_scene(spec);
  double dt = plan_time_step(s0, resolve_contact(s0)).dt;
  // Shift the start so that the onset falls at gap_fraction of a step.
  double gap = (1.0 + gap_fraction) * v * dt;
  if (wall) spec["particles"]["list"][0]["y"] = spec["particles"]["list"][0]["d"].get<double>() / 2 + gap;
  else spec["particles"]["list"][1]["x"] = spec["particles"]["list"][1]["x"].get<double>() + gap;
  Scene s = parse_scene(spec);
  auto b = create_native_backend(s, 1);
  ParticleState st;
  auto overlap = [&]() {
    b->read_state(st);
    if (wall) return st.d[0] / 2 - st.y[0];
    return 0.5 * (st.d[0] + st.d[1]) - std::abs(st.x[1] - st.x[0]);
  };
  auto rel_v = [&]() { return wall ? -st.vy[0] : st.vx[0] - st.vx[1]; };
  double prev = overlap(), t_on = -1, t_off = -1, v_in = rel_v();
  for (int k = 0; k < 100000; ++k) {
    b->step();
    double cur = overlap();
    if (t_on < 0 && cur > 0) t_on = b->time() - dt * cur / (cur - prev);
    if (t_on >= 0 && cur <= 0) {
      t_off = b->time() - dt * cur / (cur - prev);
      break;
    }
    prev = cur;
  }
  // After separation the velocities no longer change (no gravity, no other contact).
  b->step();
  b->read_state(st);
  return {-rel_v() / v_in, t_off - t_on};
}

struct Stats {
  double mean_e = 0, sd_e = 0, mean_tc = 0;
};

Stats impacts(const nlohmann::json& spec, bool wall, double v, double dt_fraction, int n) {
  Rng rng(42);
  Stats s;
  std::vector<double> es;
  for (int i = 0; i < n; ++i) {
    Impact im = run_impact(spec, wall, v, dt_fraction, rng.uniform(0, 1));
    es.push_back(im.e);
    s.mean_e += im.e / n;
    s.mean_tc += im.t_c / n;
  }
  for (double e : es) s.sd_e += (e - s.mean_e) * (e - s.mean_e) / (n - 1);
  s.sd_e = std::sqrt(s.sd_e);
  std::printf("  impacts (%s, dt = t_c * %.3g): mean e = %.5f, sd = %.5f, mean t_c = %.5g s\n", wall ? "wall" : "pair",
              dt_fraction, s.mean_e, s.sd_e, s.mean_tc);
  return s;
}

nlohmann::json frictionless(nlohmann::json spec) {
  spec["materials"]["particle_particle"]["mu"] = 0;
  spec["materials"]["particle_wall"]["mu"] = 0;
  return spec;
}

TEST(NativeNormalImpact, WallRestitutionAndContactTimeMatchClosedFormAtFineStep) {
  auto spec = frictionless(test::single_particle_on_floor(1e-3, 1e-3, 0, -0.5, 0));
  Stats s = impacts(spec, true, 0.5, 1.0 / 50, 100);
  EXPECT_NEAR(s.mean_e, 0.800, 0.005);
  EXPECT_NEAR(s.mean_tc / 3.503e-5, 1.0, 0.01);
}

TEST(NativeNormalImpact, PairRestitutionAndContactTimeMatchClosedFormAtFineStep) {
  auto spec = frictionless(test::two_particle_collision(1e-3, 1e-3, 0.5, 0));
  Stats s = impacts(spec, false, 0.5, 1.0 / 50, 100);
  EXPECT_NEAR(s.mean_e, 0.800, 0.005);
  EXPECT_NEAR(s.mean_tc / 3.5036e-5, 1.0, 0.01);
}

TEST(NativeNormalImpact, PaperStepGivesMeanRestitutionWithinOnePercent) {
  auto spec = frictionless(test::two_particle_collision(1e-3, 1e-3, 0.5, 0));
  Stats s = impacts(spec, false, 0.5, 1.0 / 10, 100);
  EXPECT_NEAR(s.mean_e, 0.800, 0.01);
  // The scatter over onset phases is reported, not asserted tightly: notes give sd ~ 0.015.
  RecordProperty("restitution_sd_at_tc_over_10", std::to_string(s.sd_e));
  EXPECT_LT(s.sd_e, 0.03);
}

TEST(NativeNormalImpact, ConstantDashpotGivesSizeDependentRestitution) {
  for (auto [d, e] : {std::pair{0.9e-3, 0.770}, std::pair{1.1e-3, 0.824}}) {
    auto spec = frictionless(test::two_particle_collision(d, d, 0.5, 0));
    Stats s = impacts(spec, false, 0.5, 1.0 / 50, 100);
    EXPECT_NEAR(s.mean_e, e, 0.005) << "d = " << d;
  }
}

TEST(NativeNormalImpact, ClampedNormalForceGivesItsOwnClosedForm) {
  auto spec = frictionless(test::two_particle_collision(1e-3, 1e-3, 0.5, 0));
  spec["native"] = {{"clamp_normal", true}};
  // With the clamp the contact ends when F_n would turn tensile, before the overlap closes:
  // measure e from velocities and compare with the closed form (0.808, 3.345e-5 s for the mean pair).
  Scene s = parse_scene(spec);
  LinearImpact li = linear_impact(5289, 8.337e-3, pair_effective_mass(s, 1e-3, 1e-3), true);
  EXPECT_NEAR(li.e, 0.808, 0.001);
  EXPECT_NEAR(li.t_c, 3.345e-5, 0.005e-5);
  Stats st = impacts(spec, false, 0.5, 1.0 / 50, 100);
  EXPECT_NEAR(st.mean_e, li.e, 0.005);
}

TEST(NativeNormalImpact, RestitutionGivenInsteadOfDashpotDerivesTheDashpot) {
  auto spec = frictionless(test::two_particle_collision(1e-3, 1e-3, 0.5, 0));
  spec["materials"]["particle_particle"].erase("nu_n");
  spec["materials"]["particle_particle"]["restitution"] = 0.8;
  Scene s = parse_scene(spec);
  ResolvedContact law = resolve_contact(s);
  EXPECT_NEAR(law.pp.nu_n, 8.337e-3, 0.002e-3);  // Table 1's nu is the e = 0.8 dashpot
  EXPECT_NEAR(law.pp_mean.e, 0.8, 1e-9);
}

}  // namespace
}  // namespace shaker
