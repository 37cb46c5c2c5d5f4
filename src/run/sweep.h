#pragma once
// Experiment specs: a scene spec plus optional sweep axes. Points are the Cartesian product of
// the axes in a fixed order (axes in the order written, values in the order listed), each an
// independent scene with a stable id and its own run directory.
//
//   "sweep": { "vibration.amplitude_over_d": [0.5, 1.0], "container.width_over_d": {"from": 50, "to": 100, "step": 25} },
//   "sweep": { "cases": [ {"container.width_over_d": 50, "particles.bed_depth_over_d": 10}, ... ] }  (zipped; any key starting with "cases")
//   "backends": ["native", "box2d"], "contact_models": ["paper_linear", "frictionless"], "seeds": [1, 2, 3]

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shaker {

struct SweepPoint {
  int index = 0;
  std::string id;          ///< directory name, e.g. "003_amplitude_over_d=1_native_paper_linear_s1"
  nlohmann::json spec;     ///< a plain scene spec (no sweep keys)
  nlohmann::json values;   ///< the swept values of this point, by axis
};

/// Expands the spec; a spec without sweep keys gives one point. Throws SpecError for bad axes, an
/// axis of more than 10000 values or a sweep of more than 100000 points (docs/input_limits.md).
/// Ids are directory-safe (run/point_id.h).
/// `backend_filter`, when set, keeps only points of that backend (the --backend switch).
std::vector<SweepPoint> expand_sweep(const nlohmann::json& spec, const std::string& backend_filter);

/// True when the spec has sweep keys ("sweep", "backends", "contact_models", "seeds").
bool is_sweep(const nlohmann::json& spec);

}  // namespace shaker
