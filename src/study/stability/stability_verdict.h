#pragma once
// Classifies one stability case from its records, by oracles independent of the backend's guards
// (docs/stability.md, "Classes"):
//   refused        - the scene was rejected before running with a clear error (exit 2);
//   stopped        - a runtime guard stopped the run, or its half-step rerun, with a clear error (exit 3);
//   stable         - it ran, and every oracle passed;
//   flagged        - it ran to the end (exit 0), and the run's own momentum_closure check, which a
//                    user's run of the paper's observables carries, marked it "suspect" with its
//                    reasons: wrong, but not silently;
//   silently wrong - it ran to the end, its own checks passed, and an oracle failed.
// The oracles: momentum closure, the stability_audit scan (finite, overlap, escape, energy), and
// agreement with a rerun at half the step. A bed is chaotic, so a run and its half-step rerun are
// two realizations, not one trajectory at two resolutions; with seed replicates the half-step
// check compares the seed-ensemble means against their seed-to-seed spread (docs/stability.md).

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

/// A case run with seed replicates: runs[k] and half_steps[k] use seed base + k (half_steps empty
/// when there is no half-step rerun). Every run passes every oracle, or the case fails; a guard stop
/// of any seed, at either step, makes the case stopped. The half-step check with R >= 2 seeds: |mean_A - mean_B| <=
/// kSigmas sqrt(se_A^2 + se_B^2) + floor, se = max(seed-to-seed sd / sqrt(R), sqrt(sum se_k^2) / R).
StabilityVerdict classify_case(const std::vector<CaseRun>& runs, const std::vector<CaseRun>& half_steps);

/// Bumped whenever classify_case changes: stored verdicts of another version are reclassified from
/// the stored runs (no rerun).
inline constexpr int kClassifierVersion = 4;

}  // namespace shaker
