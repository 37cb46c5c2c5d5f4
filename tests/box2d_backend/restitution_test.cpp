// A dropped disc rebounds with the set restitution. Box2D applies e to the relative normal speed
// after the step's gravity, so relative to pre-step velocities e_eff = e (1 + g dt / v_in)
// (shared notes box2d-facts.md section 2): exact at fast impacts, larger at slow ones.

#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "box2d_scenes.h"

namespace shaker::test::b2d {
namespace {

struct Rebound {
  double v_in = 0;   // pre-step speed of the impact step (m/s, > 0)
  double v_out = 0;  // speed after it (m/s)
  double e_eff() const { return v_out / v_in; }
};

/// A disc `gap` above the floor moving down at v0; the first step that turns vy positive.
Rebound drop_on_floor(double v0, double e_pp, double e_pw, double gap = 0.1e-3) {
  json spec = one_disc(5 * kD, 0.5 * kD + gap, 0, -v0, e_pp, 0.5, {"floor"});
  spec["materials"]["particle_wall"]["restitution"] = e_pw;
  auto b = make_backend(spec);
  ParticleState s;
  b->read_state(s);
  double vy_prev = s.vy[0];
  Rebound r;
  for (long i = 0; i < 20000 && r.v_in == 0; ++i) {
    b->step();
    b->read_state(s);
    if (vy_prev < 0 && s.vy[0] > 0) r = {-vy_prev, s.vy[0]};
    vy_prev = s.vy[0];
  }
  return r;
}

double g_dt() { return kG * static_cast<double>(static_cast<float>(2.5e-5)); }  // default box2d.static_dt

TEST(Box2DRestitution, FastImpactsReboundWithTheSetRestitution) {
  for (double e : {0.5, 0.8, 0.98}) {
    for (double v : {0.2, 1.0}) {
      Rebound r = drop_on_floor(v, e, e);
      ASSERT_GT(r.v_in, 0) << "no bounce, e = " << e << ", v = " << v;
      std::cout << "[measured] e = " << e << ", v_in = " << r.v_in << " m/s: e_eff = " << r.e_eff()
                << " (e (1 + g dt / v_in) = " << e * (1 + g_dt() / r.v_in) << ")\n";
      EXPECT_NEAR(r.e_eff(), e, 0.005);
      EXPECT_NEAR(r.e_eff(), e * (1 + g_dt() / r.v_in), 1e-4 * e);
    }
  }
}

TEST(Box2DRestitution, SlowImpactsFollowTheDocumentedGravityCorrection) {
  // Documented, not hidden: at v_in = 10 mm/s, e_eff exceeds e by g dt / v_in = 2.4 %. The speeds are
  // above each e's default threshold 1.5 g dt / (1 - e) (1.8 mm/s for 0.8, 18.4 mm/s for 0.98).
  struct Case { double e, v; };
  for (Case c : {Case{0.8, 0.002}, Case{0.8, 0.01}, Case{0.8, 0.05}, Case{0.98, 0.02}, Case{0.98, 0.05}}) {
    Rebound r = drop_on_floor(c.v, c.e, c.e, 1e-7);  // 0.1 um gap: v_in stays close to v
    ASSERT_GT(r.v_in, 0) << "no bounce at e = " << c.e << ", v = " << c.v;
    const double expected = c.e * (1 + g_dt() / r.v_in);
    std::cout << "[measured] e = " << c.e << ", v_in = " << r.v_in << " m/s: e_eff = " << r.e_eff()
              << " (e (1 + g dt / v_in) = " << expected << ")\n";
    EXPECT_NEAR(r.e_eff(), expected, 1e-4 * c.e);
  }
}

TEST(Box2DRestitution, ImpactsBelowTheThresholdAreInelastic) {
  // e = 0.98: default threshold 18.4 mm/s; an impact at 10 mm/s (solver speed v_in + g dt) stops dead.
  json spec = one_disc(5 * kD, 0.5 * kD + 1e-7, 0, -0.01, 0.98, 0.5, {"floor"});
  auto b = make_backend(spec);
  const double threshold = b->active()["restitution_threshold"]["value_m_s"];
  EXPECT_NEAR(threshold, 1.5 * g_dt() / (1 - 0.98), 1e-6 * threshold);
  ParticleState s;
  double max_vy_after = -1;
  ASSERT_TRUE(run_steps(*b, 400, [&] {
    b->read_state(s);
    max_vy_after = std::max(max_vy_after, s.vy[0]);
  }));
  std::cout << "[measured] e = 0.98, v_in 10 mm/s < threshold " << threshold << " m/s: max vy after = " << max_vy_after
            << " m/s\n";
  EXPECT_LT(max_vy_after, 1e-6);  // no rebound: the disc stays on the floor
}

TEST(Box2DRestitution, PreSolveGivesAWallRestitutionBelowTheParticles) {
  // max-mixing alone would give 0.9; the per-contact override must give 0.5.
  Rebound r = drop_on_floor(1.0, 0.9, 0.5);
  std::cout << "[measured] e_pp 0.9, e_pw 0.5: wall e_eff = " << r.e_eff() << "\n";
  EXPECT_NEAR(r.e_eff(), 0.5, 0.005);
  // The opposite order needs no override: mixing (max) already gives the wall value.
  Rebound q = drop_on_floor(1.0, 0.5, 0.9);
  EXPECT_NEAR(q.e_eff(), 0.9, 0.005);
}

TEST(Box2DRestitution, ListenerIsRegisteredOnlyWhenMixingIsWrong) {
  auto registered = [](double e_pp, double e_pw, double mu_pp, double mu_pw) {
    json spec = one_disc(5 * kD, 5 * kD, 0, 0, e_pp, mu_pp, {"floor", "left", "right"});
    spec["materials"]["particle_wall"]["restitution"] = e_pw;
    spec["materials"]["particle_wall"]["mu"] = mu_pw;
    auto b = make_backend(spec);
    json a = b->active();
    EXPECT_EQ(a["contact_listener"]["material_override"], a["contact_listener"]["registered"]);
    return a["contact_listener"]["registered"].get<bool>();
  };
  EXPECT_FALSE(registered(0.8, 0.8, 1.0, 1.0));   // Table 1
  EXPECT_FALSE(registered(0.8, 0.8, 1.0, 0.0));   // frictionless walls: wall fixture friction 0
  EXPECT_FALSE(registered(0.8, 0.8, 1.0, 0.5));   // wall fixture friction 0.25: sqrt(1 * 0.25) = 0.5
  EXPECT_FALSE(registered(0.5, 0.9, 1.0, 1.0));   // max(0.5, 0.9) = 0.9
  EXPECT_TRUE(registered(0.9, 0.5, 1.0, 1.0));    // max would give 0.9
  EXPECT_TRUE(registered(0.8, 0.8, 0.0, 0.5));    // sqrt(0 * f) = 0 for every f
}

}  // namespace
}  // namespace shaker::test::b2d
