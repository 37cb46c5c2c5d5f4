#pragma once
// The stability study's spec (docs/stability.md): a base scene and a list of cases, each a point on
// one stress axis of one backend, given as field overrides of the base. Parsed strictly: unknown
// keys, duplicate names and malformed overrides are SpecErrors naming the JSON path.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shaker {

struct StabilityCase {
  std::string name;          ///< unique, used as the case's directory name
  std::string axis;          ///< the stress axis, e.g. "stiffness x (fixed dt)"
  std::string value;         ///< the axis value as shown in the map, e.g. "x100"
  std::string backend;       ///< a backend of the table
  nlohmann::json set;        ///< dotted field path -> value (null removes the field)
  bool allow_unstable = false;  ///< run past the native time-step check (the runtime guards and the oracles judge)
  bool half_step = true;     ///< rerun at half the step and compare (off only where stated, for cost)
  int replicates = 1;        ///< seeds per step (seed, seed + 1, ...): the half-step check's noise model
  std::string note;          ///< why the case is there, shown in the table
  nlohmann::json spec;       ///< the resolved scene spec of the case (base + backend + set)
  nlohmann::json to_json() const;
};

struct StabilitySpec {
  std::string description;
  int replicates = 1;  ///< the cases' default seed replicates
  std::vector<StabilityCase> cases;
};

/// Parses the stability spec; the scenes themselves are validated when each case is run.
StabilitySpec parse_stability_spec(const nlohmann::json& j);

/// Applies one dotted-path override (null erases the field) to a spec.
void apply_field(nlohmann::json& spec, const std::string& dotted_path, const nlohmann::json& value);

/// The same scene with seed + k (the k-th seed replicate; k = 0 is the scene itself).
nlohmann::json replicate_spec(const nlohmann::json& spec, int k);

}  // namespace shaker
