#pragma once
// Contact-level work-precision cases with closed-form answers: single impacts of Table 1 particles,
// run through the Backend interface on a ladder of time steps, measured against the linear
// spring-dashpot closed forms (src/contact/linear_contact.h; docs/work_precision.md). No CLI here:
// `shaker precision` (src/app/precision_command.cpp) prints and writes.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/backend.h"

namespace shaker {

/// One measured quantity of a case at one setting. closed_form / rel_error are NaN where no closed
/// form applies (Box2D contact duration); rel_error is signed: measured / closed_form - 1.
struct PrecisionQuantity {
  std::string name;     ///< "e", "t_c", "t_c_steps", "dvt", "omega", "beta"
  std::string unit;     ///< "", "s", "m/s", "rad/s"
  double measured = 0;  ///< mean over the onset phases
  double sd = 0;        ///< standard deviation over the onset phases
  double closed_form = 0;
  double rel_error = 0;
  std::string note;
};

/// One (backend, case, setting) point.
struct PrecisionRow {
  std::string backend, case_name;
  double fraction = 0;       ///< dt / t_c of the mean pair (the ladder's setting)
  std::string setting;       ///< "t_c/5" ...
  double dt_s = 0;           ///< the backend's own dt()
  int phases = 0;            ///< contact-onset phases averaged over
  long steps = 0;            ///< steps over all phases (what the wall time covers)
  double contact_steps = 0;  ///< mean steps with contact_count() > 0 per impact
  double wall_time_s = 0;    ///< min over the repeats of the summed step() time of all phases
  std::vector<PrecisionQuantity> quantities;

  const PrecisionQuantity* find(const std::string& name) const;
};

struct PrecisionOptions {
  std::vector<double> fractions{0.2, 0.1, 0.05, 0.02, 0.01};
  int repeat = 3;  ///< timed runs per case; the minimum is kept
  int phases = 8;  ///< contact-onset phases (i + 0.5) / phases of a step, averaged
};

/// The cases, in output order: normal_pair, normal_wall, oblique_sliding.
const std::vector<std::string>& precision_cases();

/// Runs one case on one backend at dt = fraction * t_c (native: time_step.fraction_of_contact_time;
/// Box2D: box2d.static_dt). Throws std::runtime_error on a numerical failure or no separation.
PrecisionRow run_precision_case(const BackendEntry& backend, const std::string& case_name, double fraction,
                                const PrecisionOptions& opt);

/// The closed forms and case parameters (speeds, materials, the sliding-regime check), as JSON.
nlohmann::json precision_closed_forms();

/// The settings a backend actually used for these cases that matter to the comparison (Box2D:
/// restitution per pair type, restitution threshold and its source; native: clamp, contact model).
nlohmann::json precision_backend_settings(const BackendEntry& backend);

/// "t_c/5" for 0.2.
std::string precision_setting_label(double fraction);

}  // namespace shaker
