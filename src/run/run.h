#pragma once
// One scene on one backend: settle, warm up, measure with the requested observers, and write
// DIR/result.json (atomically). The run never writes a result for bad input (SpecError).

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "backend/backend.h"
#include "scene/scene.h"

namespace shaker {

struct RunOptions {
  int threads = 1;
  bool quiet = false;
  std::filesystem::path out_dir = "out";
  std::string label;  ///< shown in the progress line
};

struct RunOutcome {
  std::string status;   ///< ok, unstable, suspect, unsettled
  int exit_code = 0;    ///< 0 ok (also suspect/unsettled: reported, not failed), 3 numerical failure
  nlohmann::json result;
};

/// Runs the scene. Throws SpecError for bad input before anything is written.
RunOutcome run_scene(const Scene& scene, const BackendEntry& backend, const RunOptions& options);

/// Measured settled surface height above the floor (m): the median over columns of width 2 d of
/// the highest particle top in the column (columns with no particle are skipped).
double settled_surface_height(const ParticleState& s, double floor_y, double width, double d_mean);

}  // namespace shaker
