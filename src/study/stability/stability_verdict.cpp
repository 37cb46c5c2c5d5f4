#include "study/stability/stability_verdict.h"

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

/// Mean and standard error of one audited quantity over the seeds: with one seed its own (batch)
/// standard error; with several, the seed-to-seed standard deviation / sqrt(R), never below the
/// runs' own errors combined (three seeds can agree by chance).
struct Ensemble {
  double mean = 0, se = 0;
  bool ok = false;
};

Ensemble ensemble(const std::vector<const nlohmann::json*>& blocks) {
  Ensemble e;
  const double n = static_cast<double>(blocks.size());
  double sum = 0, se2 = 0;
  for (const auto* b : blocks) {
    if (!b->is_object() || (*b)["mean"].is_null()) return e;
    sum += (*b)["mean"].get<double>();
    se2 += std::pow((*b)["se"].get<double>(), 2);
  }
  e.mean = sum / n;
  e.se = std::sqrt(se2) / n;
  if (blocks.size() >= 2) {
    double ss = 0;
    for (const auto* b : blocks) ss += std::pow((*b)["mean"].get<double>() - e.mean, 2);
    e.se = std::max(e.se, std::sqrt(ss / (n - 1) / n));
  }
  e.ok = true;
  return e;
}

/// The step and half-step ensembles agree when their difference is within kSigmas combined
/// standard errors plus a floor.
OracleCheck agree(const std::string& what, const std::vector<const nlohmann::json*>& a,
                  const std::vector<const nlohmann::json*>& b, double floor_abs, double floor_frac) {
  OracleCheck c{"half_step", true, ""};
  const Ensemble ea = ensemble(a), eb = ensemble(b);
  if (!ea.ok || !eb.ok) {
    c.passed = false;
    c.detail = what + ": no measured cycle to compare";
    return c;
  }
  const double tol = kHalfStepSigmas * std::hypot(ea.se, eb.se) + floor_abs +
                     floor_frac * std::max(std::abs(ea.mean), std::abs(eb.mean));
  c.passed = std::abs(ea.mean - eb.mean) <= tol;
  c.detail = what + " " + fmt(ea.mean) + " vs " + fmt(eb.mean) + " at half step (tolerance " + fmt(tol) +
             (a.size() > 1 ? ", " + std::to_string(a.size()) + " seeds each" : std::string()) + ")";
  return c;
}

bool stopped(const CaseRun& r) { return !r.refused && r.result.value("status", "") == "unstable"; }

/// The closure and audit checks of one run; `label` prefixes the details of a replicate seed.
void run_checks(const CaseRun& run, const std::string& label, std::vector<OracleCheck>& out) {
  // Momentum closure (its own observer; not applicable to a static scene).
  const auto& obs = run.result.value("observables", nlohmann::json::object());
  if (obs.contains("momentum_closure") && obs["momentum_closure"].value("applicable", false)) {
    const auto& m = obs["momentum_closure"];
    OracleCheck c{"closure", m.value("status", "") == "ok", label};
    c.detail += "impulse / (M g T + dP) = " + fmt(m.value("ratio", 0.0));
    if (!c.passed) {
      c.detail += " (reasons:";
      for (const auto& r : m.value("reasons", nlohmann::json::array())) c.detail += " " + r.get<std::string>();
      c.detail += ")";
    }
    out.push_back(c);
  }
  if (const nlohmann::json* a = audit_of(run.result)) {
    const long frames = a->value("frames", 0L);
    out.push_back({"finite", a->value("non_finite_frames", 0L) == 0 && frames > 0,
                   label + std::to_string(a->value("non_finite_frames", 0L)) + " of " + std::to_string(frames) + " frames non-finite"});
    const long esc = a->value("escapes", 0L);
    out.push_back({"escape", esc == 0, label + std::to_string(esc) + " particle-frames outside the container"});
    const double ov = a->value("max_overlap_fraction", 0.0), ov_lim = a->value("overlap_limit", 0.0);
    out.push_back({"overlap", ov <= ov_lim, label + "largest overlap " + fmt(ov) + " of the smaller diameter (limit " + fmt(ov_lim) + ")"});
    const double en = a->value("max_energy_ratio", 0.0), en_lim = a->value("energy_limit", 0.0);
    out.push_back({"energy", en <= en_lim, label + "largest energy ratio " + fmt(en) + " (limit " + fmt(en_lim) + ")"});
  } else {
    out.push_back({"finite", false, label + "no stability_audit block: the case must request the stability_audit observable"});
  }
}

}  // namespace

StabilityVerdict classify_case(const CaseRun& run, const std::optional<CaseRun>& half) {
  return classify_case(std::vector<CaseRun>{run}, half ? std::vector<CaseRun>{*half} : std::vector<CaseRun>{});
}

StabilityVerdict classify_case(const std::vector<CaseRun>& runs, const std::vector<CaseRun>& halves) {
  StabilityVerdict v;
  const CaseRun& run = runs.at(0);
  if (run.refused) {
    v.cls = "refused";
    v.summary = run.error_path + ": " + run.error_message;
    return v;
  }
  const bool replicated = runs.size() > 1;
  auto label = [&](std::size_t k) { return replicated ? "seed +" + std::to_string(k) + ": " : std::string(); };
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (runs[k].refused) {  // a later seed refused where the first ran: its packing was refused
      v.cls = "refused";
      v.summary = label(k) + runs[k].error_path + ": " + runs[k].error_message;
      return v;
    }
    if (stopped(runs[k])) {
      v.cls = "stopped";
      const auto& f = runs[k].result.value("failure", nlohmann::json::object());
      v.summary = label(k) + "guard \"" + f.value("kind", std::string("?")) + "\" at step " +
                  std::to_string(f.value("step", 0L)) + ": " + f.value("message", std::string(""));
      return v;
    }
  }
  // A guard that stops a half-step rerun is as clear an error as one that stops the run: the user
  // running that step is told (e.g. grains thrown over the walls in one seed at Gamma = 10).
  for (std::size_t k = 0; k < halves.size(); ++k)
    if (stopped(halves[k])) {
      v.cls = "stopped";
      const auto& f = halves[k].result.value("failure", nlohmann::json::object());
      v.summary = "half step, " + (replicated ? label(k) : std::string()) + "guard \"" + f.value("kind", std::string("?")) +
                  "\" at step " + std::to_string(f.value("step", 0L)) + ": " + f.value("message", std::string(""));
      return v;
    }
  for (std::size_t k = 0; k < runs.size(); ++k) run_checks(runs[k], label(k), v.checks);

  if (!halves.empty()) {
    bool all_ran = halves.size() == runs.size();
    for (const auto& h : halves) all_ran = all_ran && !h.refused;
    if (!all_ran) {
      v.checks.push_back({"half_step", false, "a half-step rerun did not run to the end"});
    } else {
      std::vector<const nlohmann::json*> com_a, com_b, ke_a, ke_b;
      bool audited = true;
      for (std::size_t k = 0; k < runs.size(); ++k) {
        const nlohmann::json* a = audit_of(runs[k].result);
        const nlohmann::json* b = audit_of(halves[k].result);
        if (!a || !b) {
          audited = false;
          break;
        }
        com_a.push_back(&(*a)["com_over_d"]), com_b.push_back(&(*b)["com_over_d"]);
        ke_a.push_back(&(*a)["ke_rel_J"]), ke_b.push_back(&(*b)["ke_rel_J"]);
      }
      if (audited) {
        v.checks.push_back(agree("centre-of-mass height / d", com_a, com_b, kHalfStepComFloorD, 0));
        v.checks.push_back(agree("kinetic energy rel. container (J)", ke_a, ke_b, 0, kHalfStepKeFloorFraction));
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
  for (const auto& r : runs)
    if (r.result.value("status", "") == "unsettled") {
      v.summary += " (settling criterion not reached: unsettled)";
      break;
    }
  return v;
}

}  // namespace shaker
