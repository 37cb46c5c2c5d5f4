#pragma once
// A state file: a bed saved at the end of settling, at the end of a run or every N cycles, to
// start another run from (particles.from_state), to continue a killed run (a checkpoint) or to
// share one settled bed among a sweep's points (the settle cache). Versioned CBOR (RFC 8949,
// nlohmann::json's writer), written atomically. Layout: docs/restart.md.
//
// It holds two things. The particles, portable to either backend: positions in the container's
// frame, velocities relative to the container, spins and diameters, in spawn order. And the
// backend's own section (Backend::save_state): everything its next step needs, restored exactly
// when the scene has the same dynamics (the section's key). A checkpoint taken while measuring
// also holds the observers' accumulators and the run's progress.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace shaker {

struct SavedState {
  static constexpr int kVersion = 1;
  std::string backend;                  ///< the backend that wrote it
  std::string phase;                    ///< "settled", "warmed", "measuring" (a checkpoint) or "final"
  double t = 0;                         ///< s, the backend's clock
  long steps = 0;
  double container_y = 0, container_vy = 0;  ///< m, m/s
  std::vector<ParticleInit> particles;  ///< container frame, velocities relative to the container
  double d_mean = 0;                    ///< m, the mean diameter of the scene that saved it (its d)
  nlohmann::json settle;                ///< the record's settle block of the run that settled it
  double settled_height = 0;            ///< m, its settled surface height
  nlohmann::json backend_state;         ///< Backend::save_state()
  nlohmann::json run;                   ///< checkpoints: the run's key, cycles done, observers, elapsed time
  std::string spec_summary;             ///< one line: what scene saved it (for people)
};

/// Writes the file atomically (a failed write leaves no file and throws naming it).
void write_saved_state(const std::filesystem::path& file, const SavedState& s);
/// Reads a state file; throws StateError naming the file and what is wrong with it.
SavedState read_saved_state(const std::filesystem::path& file);

}  // namespace shaker
