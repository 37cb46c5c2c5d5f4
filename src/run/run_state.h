#pragma once
// The states a run saves and starts from (docs/restart.md): a bed captured from a backend, the
// settle cache's key, the key that ties a checkpoint to the run it belongs to, and the cache's
// lock. The file format is scene/saved_state.h.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "backend/backend.h"
#include "scene/saved_state.h"
#include "scene/scene.h"

namespace shaker {

/// The backend's state now: portable particles (container frame, spawn order) and its own section.
SavedState capture_state(const Backend& backend, const Scene& scene, const std::string& phase);

/// What settling depends on: the spec without what only acts once the container moves (vibration,
/// warm-up and measured cycles, the stopping rule, observables, frames, description), with the
/// backend and the time step it resolved (and the build, unless `with_build` is false: records of
/// several builds are grouped by bed). Two points with the same key settle to the same bits.
std::string settle_cache_key(const Scene& scene, const std::string& backend, double dt, bool with_build = true);

/// Ties a checkpoint to its run: the spec as given, the backend, the measured cycles of the round
/// and the build (another build may round differently).
std::string checkpoint_key(const Scene& scene, const std::string& backend);

/// FNV-1a of a text, 16 hex digits.
std::string text_hash(const std::string& text);

/// The settle cache's entry for a key: DIR/<key>.state. While one process settles the bed, the
/// others wait for it (DIR/<key>.lock holds its host and pid; a stale lock is taken over).
class PointLock;

class SettleCacheEntry {
 public:
  SettleCacheEntry(std::filesystem::path dir, const std::string& key);
  ~SettleCacheEntry();
  SettleCacheEntry(const SettleCacheEntry&) = delete;
  SettleCacheEntry& operator=(const SettleCacheEntry&) = delete;
  /// The settled bed, waiting while another live process makes it; nullopt = settle it here
  /// (this process then holds the lock until store() or destruction).
  std::optional<SavedState> find();
  void store(const SavedState& s);
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path dir_, file_, lock_;
  std::unique_ptr<PointLock> held_;  ///< while this process settles the bed
};

}  // namespace shaker
