#include "app/stability_verdict.h"

#include <cmath>
#include <sstream>

namespace shaker {

nlohmann::json StabilityVerdict::to_json() const {
  nlohmann::json c = nlohmann::json::array();
  for (const auto& k : checks) c.push_back({{"oracle", k.oracle}, {"passed", k.passed}, {"detail", k.detail}});
  return {{"class", cls}, {"summary", summary}, {"checks", c}};
}

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

const nlohmann::json* audit_of(const nlohmann::json& result) {
  if (!result.contains("observables")) return nullptr;
  const auto& o = result["observables"];
  return o.contains("stability_audit") ? &o["stability_audit"] : nullptr;
}

/// a and b agree when their difference is within kSigmas combined standard errors plus a floor.
OracleCheck agree(const std::string& what, const nlohmann::json& a, const nlohmann::json& b, double floor_abs,
                  double floor_frac) {
  OracleCheck c{"half_step", true, ""};
  if (!a.is_object() || !b.is_object() || a["mean"].is_null() || b["mean"].is_null()) {
    c.passed = false;
    c.detail = what + ": no measured cycle to compare";
    return c;
  }
  const double ma = a["mean"], mb = b["mean"], sa = a["se"], sb = b["se"];
  const double tol = kHalfStepSigmas * std::sqrt(sa * sa + sb * sb) + floor_abs + floor_frac * std::max(std::abs(ma), std::abs(mb));
  c.passed = std::abs(ma - mb) <= tol;
  c.detail = what + " " + fmt(ma) + " vs " + fmt(mb) + " at half step (tolerance " + fmt(tol) + ")";
  return c;
}

}  // namespace

StabilityVerdict classify_case(const CaseRun& run, const std::optional<CaseRun>& half) {
  StabilityVerdict v;
  if (run.refused) {
    v.cls = "refused";
    v.summary = run.error_path + ": " + run.error_message;
    return v;
  }
  if (run.result.value("status", "") == "unstable") {
    v.cls = "stopped";
    const auto& f = run.result.value("failure", nlohmann::json::object());
    v.summary = "guard \"" + f.value("kind", std::string("?")) + "\" at step " + std::to_string(f.value("step", 0L)) + ": " +
                f.value("message", std::string(""));
    return v;
  }

  // Momentum closure (its own observer; not applicable to a static scene).
  const auto& obs = run.result.value("observables", nlohmann::json::object());
  if (obs.contains("momentum_closure") && obs["momentum_closure"].value("applicable", false)) {
    const auto& m = obs["momentum_closure"];
    OracleCheck c{"closure", m.value("status", "") == "ok", ""};
    c.detail = "impulse / (M g T + dP) = " + fmt(m.value("ratio", 0.0));
    if (!c.passed) {
      c.detail += " (reasons:";
      for (const auto& r : m.value("reasons", nlohmann::json::array())) c.detail += " " + r.get<std::string>();
      c.detail += ")";
    }
    v.checks.push_back(c);
  }

  if (const nlohmann::json* a = audit_of(run.result)) {
    const long frames = a->value("frames", 0L);
    v.checks.push_back({"finite", a->value("non_finite_frames", 0L) == 0 && frames > 0,
                        std::to_string(a->value("non_finite_frames", 0L)) + " of " + std::to_string(frames) + " frames non-finite"});
    const long esc = a->value("escapes", 0L);
    v.checks.push_back({"escape", esc == 0, std::to_string(esc) + " particle-frames outside the container"});
    const double ov = a->value("max_overlap_fraction", 0.0), ov_lim = a->value("overlap_limit", 0.0);
    v.checks.push_back({"overlap", ov <= ov_lim, "largest overlap " + fmt(ov) + " of the smaller diameter (limit " + fmt(ov_lim) + ")"});
    const double en = a->value("max_energy_ratio", 0.0), en_lim = a->value("energy_limit", 0.0);
    v.checks.push_back({"energy", en <= en_lim, "largest energy ratio " + fmt(en) + " (limit " + fmt(en_lim) + ")"});
  } else {
    v.checks.push_back({"finite", false, "no stability_audit block: the case must request the stability_audit observable"});
  }

  if (half) {
    if (half->refused || half->result.value("status", "") == "unstable") {
      v.checks.push_back({"half_step", false, "the half-step rerun did not run to the end"});
    } else {
      const nlohmann::json* a = audit_of(run.result);
      const nlohmann::json* b = audit_of(half->result);
      if (a && b) {
        v.checks.push_back(agree("centre-of-mass height / d", (*a)["com_over_d"], (*b)["com_over_d"], kHalfStepComFloorD, 0));
        v.checks.push_back(agree("kinetic energy rel. container (J)", (*a)["ke_rel_J"], (*b)["ke_rel_J"], 0, kHalfStepKeFloorFraction));
      }
    }
  }

  std::string failed;
  bool closure_flagged = false;
  for (const auto& c : v.checks)
    if (!c.passed) {
      failed += (failed.empty() ? "" : "; ") + c.oracle + ": " + c.detail;
      closure_flagged = closure_flagged || c.oracle == "closure";
    }
  v.cls = failed.empty() ? "stable" : closure_flagged ? "flagged" : "silently_wrong";
  v.summary = failed.empty() ? "every oracle passed" : failed;
  if (run.result.value("status", "") == "unsettled") v.summary += " (settling criterion not reached: unsettled)";
  return v;
}

}  // namespace shaker
