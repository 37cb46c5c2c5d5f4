#pragma once
// The physical parameters of a scene point that the figures and claims need (W/d, H/d, a/d, a ω,
// Γ, μ_pw, ...), read by parsing the run's own spec with the project's scene parser, so the report
// resolves synonyms (width vs width_over_d, amplitude vs gamma, count vs bed_depth_over_d) exactly
// as the run did. Unparseable specs give NaN facts (rendered "n/a"), never an error.

#include <string>

#include <nlohmann/json.hpp>

#include "results/combined.h"

namespace shaker::report {

struct SceneFacts {
  bool parsed = false;
  std::string parse_error;
  double d_m = kNaN;              ///< mean diameter d
  double W_over_d = kNaN;         ///< container width
  double H_nominal_over_d = kNaN; ///< bed_depth_over_d, or N / (W/d) (Table 1: N = (H/d)(W/d))
  double a_over_d = kNaN;         ///< vibration amplitude
  double frequency_hz = kNaN;
  double a_omega_m_s = kNaN;      ///< peak container velocity a 2 pi f
  double gamma = kNaN;            ///< a (2 pi f)^2 / g
  double mu_pw = kNaN, mu_pp = kNaN;
  double restitution = kNaN;      ///< particle-particle restitution: given, else the resolved mean pair's
  double tilt_left_deg = kNaN, tilt_right_deg = kNaN;  ///< side walls' lean from the vertical, positive outward
  /// The paper's stated contact choices and the project's defaults for the unstated ones: k_t = k_n
  /// (both pair kinds), no normal clamp, solid-sphere inertia, the Coulomb cap mu max(F_n, 0),
  /// side-wall friction at every phase. False for a sensitivity variant.
  bool default_contact_choices = false;
  /// Both side walls lean by the same angle (deg), NaN otherwise.
  double tilt_deg() const { return tilt_left_deg == tilt_right_deg ? tilt_left_deg : kNaN; }
  /// Container aspect ratio α = H/W from the nominal depth.
  double alpha() const { return H_nominal_over_d / W_over_d; }
};

/// Facts of `spec` (a spec.source); `result` (its result.json) supplies the resolved restitution.
SceneFacts scene_facts(const nlohmann::json& spec, const nlohmann::json& result);

}  // namespace shaker::report
