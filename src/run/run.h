#pragma once
// One scene on one backend: settle, warm up, measure with the requested observers, and write
// DIR/result.json (atomically). The run never writes a result for bad input (SpecError).

#include <filesystem>
#include <stdexcept>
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
  /// Cycles (warm-up and measured) between checkpoints to out_dir/checkpoint.state (0: none). A run
  /// that finds a checkpoint of its own spec, backend and build there continues from it, whatever
  /// this setting; the checkpoint is removed when the record is written.
  long checkpoint_every = 0;
  bool save_settled = false;  ///< write out_dir/settled.state at the end of settling
  bool save_final = false;    ///< write out_dir/final.state at the end of the run
  /// The settle cache's directory ("" = none): points that settle the same bed share it. Used only
  /// with a backend whose restart is exact, so it changes no number.
  std::filesystem::path settle_cache;
  /// Tests only: stop (throw RunInterrupted) right after writing this many checkpoints, as a kill would.
  int interrupt_after_checkpoints = 0;
};

/// Thrown by a run told to stop after a checkpoint (RunOptions::interrupt_after_checkpoints).
struct RunInterrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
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
