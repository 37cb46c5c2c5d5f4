#pragma once
// Classifies one stability case from its records, by oracles independent of the backend's guards
// (docs/stability.md, "Classes"):
//   refused        - the scene was rejected before running with a clear error (exit 2);
//   stopped        - a runtime guard stopped the run with a clear error (exit 3);
//   stable         - it ran, and every oracle passed;
//   flagged        - it ran to the end (exit 0), and the run's own momentum_closure check, which a
//                    user's run of the paper's observables carries, marked it "suspect" with its
//                    reasons: wrong, but not silently;
//   silently wrong - it ran to the end, its own checks passed, and an oracle failed.
// The oracles: momentum closure, the stability_audit scan (finite, overlap, escape, energy), and
// agreement with a rerun at half the step.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shaker {

/// What one run of a case gave: refused (spec error), or its result.json.
struct CaseRun {
  bool refused = false;
  std::string error_path, error_message;  ///< when refused
  nlohmann::json result;                  ///< result.json (when not refused); status "unstable" = stopped (exit 3)
};

struct OracleCheck {
  std::string oracle;   ///< closure, finite, overlap, escape, energy, half_step
  bool passed = true;
  std::string detail;
};

struct StabilityVerdict {
  std::string cls;      ///< refused, stopped, stable, flagged, silently_wrong
  std::string summary;  ///< one line: the error, the guard, or the failed oracles
  std::vector<OracleCheck> checks;
  nlohmann::json to_json() const;
};

/// Half-step agreement tolerances: |a - b| <= kSigmas * sqrt(se_a^2 + se_b^2) + floor.
inline constexpr double kHalfStepSigmas = 3;
inline constexpr double kHalfStepComFloorD = 0.1;      ///< centre-of-mass height, in mean diameters
inline constexpr double kHalfStepKeFloorFraction = 0.05;  ///< kinetic energy, of the larger mean

StabilityVerdict classify_case(const CaseRun& run, const std::optional<CaseRun>& half_step);

/// Bumped whenever classify_case changes: stored verdicts of another version are reclassified from
/// the stored runs (no rerun).
inline constexpr int kClassifierVersion = 2;

}  // namespace shaker
