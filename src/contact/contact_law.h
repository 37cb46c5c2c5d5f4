#pragma once
// A contact model resolved for one scene: the plain parameters every kernel reads, the
// calibration that makes models comparable, and the derived values reported by `validate`.

#include <string>

#include <nlohmann/json.hpp>

#include "contact/contact_model.h"
#include "contact/linear_contact.h"
#include "contact/pair_law.h"
#include "scene/scene.h"

namespace shaker {

/// Restitution and contact time of a pair at a reference impact speed, as the resolved law gives them.
struct ImpactFigures {
  double m_eff = 0, e = 0, t_c = 0;
};

struct ResolvedContact {
  ContactModel model;
  bool clamp = false;     ///< normal force clamped at >= 0
  PairLaw pp, pw;
  double v_ref = 0;       ///< reference impact speed of the calibration (m/s)
  ImpactFigures pp_mean, pw_mean, pp_small, pp_large;  ///< pairs of d_mean, d_mean-wall, d_min, d_max
  double e_compressive_pw = 0;  ///< compressive rebound ratio of the mean wall contact (linear model)
  double dt_stable = 0;         ///< largest stable dt of the stiffest mode (s)
  std::string stiffest_mode;    ///< which mode sets dt_stable
  nlohmann::json to_json() const;
};

/// Resolves the scene's contact model. The paper's model uses the spec's k, nu (or nu from e)
/// directly; every other model is calibrated to the paper model's mean-pair e and t_c at v_ref.
ResolvedContact resolve_contact(const Scene& scene);

/// Normal impact of a resolved law by fine numerical integration (RK4 on the normal and damping
/// sub-models' kernels, normal_force.h). Remembered per inputs (a calibration integrates many):
/// the same figures for the same inputs.
ImpactFigures simulate_normal_impact(const ContactModel& model, const PairLaw& law, double m_eff, double v0,
                                     bool clamp);
/// How many impacts simulate_normal_impact has integrated in this process (not remembered ones).
long normal_impact_integrations();

/// The snapped time step of the native backend.
struct TimeStepPlan {
  double dt = 0;            ///< s, snapped
  double dt_requested = 0;  ///< s
  long steps_per_cycle = 0; ///< 0 when the container does not vibrate
  double dt_over_tc = 0;    ///< dt / t_c of the mean particle pair
};
TimeStepPlan plan_time_step(const Scene& scene, const ResolvedContact& law);

/// Effective mass of the pair (d1, d2), or of a particle against a wall (d2 = 0).
double pair_effective_mass(const Scene& scene, double d1, double d2);
/// 1 + m R^2 / I: 3.5 for a solid sphere, 3 for a disc. The tangential spring rings sqrt of this faster.
double rotational_factor(Inertia inertia);

}  // namespace shaker
