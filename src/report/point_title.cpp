#include "report/point_title.h"

#include "results/format.h"
#include "study/claims/claim_rules.h"

namespace shaker::report {

std::string point_title(const ScenePoint& pt) {
  const SceneFacts& f = pt.facts;
  std::string s = "W/d " + fmt(f.W_over_d) + ", H/d " + fmt(f.H_nominal_over_d) + ", a/d " + fmt(f.a_over_d) + ", " +
                  fmt(f.frequency_hz) + " Hz";
  if (table1_scene(f)) return "Table 1 (" + s + ") · " + pt.name;
  if (f.mu_pw != 1) s += ", μ_pw " + fmt(f.mu_pw);
  if (f.mu_pp != 1) s += ", μ_pp " + fmt(f.mu_pp);
  if (f.tilt_left_deg != 0 || f.tilt_right_deg != 0)
    s += f.tilt_left_deg == f.tilt_right_deg ? ", walls lean " + fmt(f.tilt_left_deg) + "°"
                                             : ", walls lean " + fmt(f.tilt_left_deg) + "°/" + fmt(f.tilt_right_deg) + "°";
  if (!f.default_contact_choices) s += ", a sensitivity variant";
  return s + " · " + pt.name;
}

}  // namespace shaker::report
