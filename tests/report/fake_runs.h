#pragma once
// Small synthetic result.json records for the report tests: a valid scene spec (so the report can
// resolve W/d, a/d, Γ, μ_pw from it) and observable blocks whose values the test chooses.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace shaker::test::report_fixture {

/// The spec of a small shaken bed (Table 1 materials, W/d = 15, H/d = 20, a/d = 1, f = 20 Hz).
inline nlohmann::json small_spec() {
  return nlohmann::json::parse(R"({
    "seed": 1, "backend": "native", "contact_model": "paper_linear",
    "particles": {"count": 300, "diameter": {"min": 0.9e-3, "max": 1.1e-3}, "density": 2500},
    "container": {"width_over_d": 15, "wall_height_over_d": 100},
    "vibration": {"frequency": 20, "amplitude_over_d": 1.0},
    "materials": {
      "particle_particle": {"k_n": 5289, "nu_n": 8.337e-3, "k_t": 5289, "mu": 1.0},
      "particle_wall": {"k_n": 10580, "nu_n": 1.667e-2, "k_t": 10580, "mu": 1.0}},
    "time_step": {"dt": 3.504e-6},
    "run": {"warmup_cycles": 1, "measure_cycles": 200}
  })");
}

/// The Table 1 scene (docs/claims.md): W/d = 50, 1000 particles (nominal H/d = 20), f = 20 Hz, a/d = 1.
inline nlohmann::json table1_spec() {
  nlohmann::json s = small_spec();
  s["particles"]["count"] = 1000;
  s["container"]["width_over_d"] = 50;
  return s;
}

/// [v - h, v + h]
inline nlohmann::json ci(double v, double h) { return nlohmann::json::array({v - h, v + h}); }

/// A finished record: backend, contact model and seed set in the record and in its spec.
struct FakeRun {
  nlohmann::json spec = small_spec();
  std::string backend = "native", model = "paper_linear", status = "ok";
  int seed = 1;
  double cycles = 200;
  // Convection, per wall (left, right).
  std::string direction = "down";
  double J = 0.3, J_half = 0.1, w = 5, w_half = 1, h = 15, h_half = 1, H = 20;
  // Wall shear.
  double net = -3e-4, net_half = 5e-5, down = 2.5e-5, down_half = 3e-6, up = 7e-6, up_half = 1e-6;
  // Wall contacts.
  double rising = 320, rising_half = 15, falling = 85, falling_half = 4;
  bool displacement_csv = true;
  // Wall band (both walls), absent when NaN.
  double band = NAN, band_half = 0.01;
  // wall_shear.csv beside the record (the per-bin window fractions the Fig. 4 shading reads), absent when empty.
  std::string wall_shear_csv;
  double heap = NAN;  ///< surface_profile.heap_over_d (absent when NaN)
  std::string hash;   ///< final_state_hash (absent when empty)

  nlohmann::json record() const {
    nlohmann::json s = spec;
    s["backend"] = backend;
    s["contact_model"] = model;
    s["seed"] = seed;
    nlohmann::json wall = {{"direction", direction}, {"J_per_cycle", J}, {"w_over_d", w}, {"h_over_d", h},
                           {"h_over_H", h / H}, {"J_over_w_d", J / w},
                           {"ci95", {{"J_per_cycle", ci(J, J_half)}, {"w_over_d", ci(w, w_half)}, {"h_over_d", ci(h, h_half)},
                                     {"h_over_H", ci(h / H, h_half / H)}, {"J_over_w_d", ci(J / w, J_half / w)}}}};
    if (std::isfinite(band)) {
      wall["band_dy_rel_over_d_per_cycle"] = band;
      wall["ci95"]["band_dy_rel_over_d_per_cycle"] = ci(band, band_half);
    }
    nlohmann::json shear = {
        {"applicable", true}, {"cycles", cycles}, {"bed_weight_N", 0.004},
        {"net_tangential_N", net}, {"impulse_down_Ns", down}, {"impulse_up_Ns", up}, {"down_up_ratio", down / up},
        {"net_by_window", {{"flight", net * 0.1}, {"impact", net * 0.2}, {"rest", net * 0.7}}},
        {"phase_deg", {45, 135, 225, 315}}, {"tangential_N", {-1e-4, 2e-5, -8e-4, -3e-4}},
        {"tangential_ci95_N", {ci(-1e-4, 2e-5), ci(2e-5, 1e-5), ci(-8e-4, 1e-4), ci(-3e-4, 5e-5)}},
        {"ci95", {{"net_tangential_N", ci(net, net_half)}, {"impulse_down_Ns", ci(down, down_half)},
                  {"impulse_up_Ns", ci(up, up_half)}, {"down_up_ratio", ci(down / up, 0.1 * down / up)},
                  {"net_by_window", {{"flight", ci(net * 0.1, net_half * 0.1)}, {"impact", ci(net * 0.2, net_half * 0.2)},
                                     {"rest", ci(net * 0.7, net_half * 0.7)}}}}}};
    nlohmann::json contacts = {
        {"applicable", true}, {"cycles", cycles}, {"onsets_rising_per_cycle", rising}, {"onsets_falling_per_cycle", falling},
        {"phase_deg", {45, 135, 225, 315}}, {"contacts_mean", {13, 12, 5, 9}}, {"per_cycle", {30, 40, 10, 20}},
        {"per_cycle_ci95", {ci(30, 2), ci(40, 2), ci(10, 1), ci(20, 2)}},
        {"ci95", {{"onsets_rising_per_cycle", ci(rising, rising_half)}, {"onsets_falling_per_cycle", ci(falling, falling_half)}}}};
    nlohmann::json out = {{"schema_version", 1}, {"status", status}, {"backend", backend}, {"contact_model", model}, {"seed", seed},
            {"particles", 300}, {"spec", {{"source", s}, {"resolved", nlohmann::json::object()}}},
            {"observables",
             {{"displacement_field", {{"applicable", true}, {"file", "displacement_field.csv"}, {"cycles", cycles}, {"d_mean_m", 1e-3}}},
              {"convection", {{"applicable", true}, {"cycles", cycles}, {"H_over_d", H}, {"left", wall}, {"right", wall}}},
              {"wall_shear", shear},
              {"wall_contacts", contacts}}}};
    if (!hash.empty()) out["final_state_hash"] = hash;
    if (std::isfinite(heap))
      out["observables"]["surface_profile"] = {{"applicable", true}, {"cycles", cycles}, {"heap_over_d", heap},
                                               {"ci95", {{"heap_over_d", ci(heap, 0.1)}}}};
    return out;
  }

  /// Writes DIR/result.json (and displacement_field.csv).
  void write(const std::filesystem::path& dir) const {
    std::filesystem::create_directories(dir);
    write_json(dir / "result.json", record());
    if (!wall_shear_csv.empty()) std::ofstream(dir / "wall_shear.csv") << wall_shear_csv;
    if (displacement_csv) {
      std::string csv = "ix,iy,x_m,y_m,n,dx_m,dy_m,se_dx_m,se_dy_m\n";
      for (int iy = 0; iy < 3; ++iy)
        for (int ix = 0; ix < 4; ++ix)
          csv += std::to_string(ix) + "," + std::to_string(iy) + "," + std::to_string(0.001 + 0.002 * ix) + "," +
                 std::to_string(0.001 + 0.002 * iy) + ",200," + (ix < 2 ? "1e-5" : "-1e-5") + "," +
                 (ix == 0 || ix == 3 ? "-2e-5" : "2e-5") + ",1e-6,1e-6\n";
      std::ofstream(dir / "displacement_field.csv") << csv;
    }
  }
};

/// A work-precision record (docs/work_precision.md, "Bed-level work-precision"): the Table 1 bed's
/// observables as smooth 72-bin profiles, shifted by test-chosen offsets so each error is known in
/// closed form (a constant offset c on a force profile: RMS error |c|/Mg; KE × s: |s − 1|).
struct FakeWpRun {
  std::string backend = "native";
  double fraction = 0.1;                             ///< native: time_step.fraction_of_contact_time
  nlohmann::json box2d = nlohmann::json::object();   ///< Box2D: the spec's box2d block
  int seed = 1;
  double steps_per_cycle = 14270, dt_s = 3.504e-6, wall_time_s = 100, steps = 1e6;
  double mg = 0.0128;                                ///< bed weight [N]
  double floor_offset = 0, wall_offset = 0, ke_scale = 1;  ///< [N], [N], factor
  double takeoff = 45, landing = 239, net = -3.7e-4, w = 6, h = 13, J = 0.3;  ///< J per wall
  double frame_shift_deg = 0;  ///< bed_state frames at phase + shift (frames fall on whole steps)

  nlohmann::json record() const {
    nlohmann::json s = small_spec();
    s["particles"]["count"] = 1000;
    s["container"]["width_over_d"] = 50;
    s["backend"] = backend;
    s["seed"] = seed;
    s["time_step"] = {{"fraction_of_contact_time", fraction}};
    if (backend == "box2d" && !box2d.empty()) s["box2d"] = box2d;
    nlohmann::json phase = nlohmann::json::array(), frames = phase, fl = phase, tg = phase, ke = phase, ci = phase;
    for (int k = 0; k < 72; ++k) {
      const double p = 2.5 + 5 * k, r = p * 3.14159265358979 / 180, pf = 5 * k + frame_shift_deg;
      phase.push_back(p);
      frames.push_back(pf);
      fl.push_back(mg * (1 + 0.8 * std::sin(r)) + floor_offset);
      tg.push_back(-0.03 * mg * (1 + std::cos(r)) + wall_offset);
      ke.push_back(ke_scale * 1e-5 * (1.5 + std::sin(pf * 3.14159265358979 / 180)));
      ci.push_back(nlohmann::json::array({tg.back().get<double>() - 1e-4, tg.back().get<double>() + 1e-4}));
    }
    nlohmann::json wall = {{"direction", "down"}, {"J_per_cycle", J}, {"w_over_d", w}, {"h_over_d", h},
                           {"ci95", {{"J_per_cycle", nlohmann::json::array({J - 0.05, J + 0.05})}}}};
    return {{"schema_version", 1}, {"status", "ok"}, {"backend", backend},
            {"contact_model", backend == "native" ? "paper_linear" : "box2d_rigid_impulse"}, {"seed", seed},
            {"particles", 1000}, {"dt_s", dt_s}, {"steps_per_cycle", steps_per_cycle}, {"steps", steps},
            {"wall_time_s", wall_time_s},
            {"spec", {{"source", s}, {"resolved", nlohmann::json::object()}}},
            {"observables",
             {{"wall_shear", {{"applicable", true}, {"cycles", 40}, {"bed_weight_N", mg}, {"phase_deg", phase},
                              {"floor_N", fl}, {"tangential_N", tg}, {"tangential_ci95_N", ci}, {"net_tangential_N", net}}},
              {"bed_state", {{"applicable", true}, {"cycles", 40}, {"phase_deg", frames}, {"profile", {{"ke_J", ke}}},
                             {"takeoff_phase_deg", takeoff}, {"landing_phase_deg", landing}}},
              {"convection", {{"applicable", true}, {"cycles", 40}, {"left", wall}, {"right", wall}}}}}};
  }

  void write(const std::filesystem::path& dir) const {
    std::filesystem::create_directories(dir);
    write_json(dir / "result.json", record());
  }
};

/// Sets an environment variable for the lifetime of the guard (the shaker child inherits it).
class EnvGuard {
 public:
  EnvGuard(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    setenv(name, value.c_str(), 1);
  }
  ~EnvGuard() {
    if (had_) setenv(name_, old_.c_str(), 1);
    else unsetenv(name_);
  }
  EnvGuard(const EnvGuard&) = delete;
  EnvGuard& operator=(const EnvGuard&) = delete;

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

}  // namespace shaker::test::report_fixture
