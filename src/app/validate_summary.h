#pragma once
// What `shaker validate` prints for people: per scene the derived numbers a user checks before a
// run (contact time, restitution per pair and wall, Γ, steps per cycle, the stable bound and its
// margin, the cost), the backends' settings and ignored fields, the defaults chosen and the
// plausibility warnings. The full resolved JSON is printed with --json instead.

#include <string>

#include <nlohmann/json.hpp>

namespace shaker {

/// `point`: validate's JSON of one scene point (id, values, scene, backends, defaults_chosen,
/// warnings). `detail`: the whole summary; otherwise one line (the points of a sweep after the first).
std::string validate_point_summary(const nlohmann::json& point, bool detail);

/// The estimated machine time (s) and memory (bytes) of a run of `point` on its own backend, one
/// thread; NaN when the point does not say enough. From the costs measured on the reference machine
/// (docs/performance.md).
struct RunEstimate {
  double seconds = 0, bytes = 0;
};
RunEstimate estimate_run(const nlohmann::json& point);

}  // namespace shaker
