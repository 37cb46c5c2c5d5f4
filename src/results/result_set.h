#pragma once
// The report's inputs: every result.json under the given directories, filtered to finished runs
// and grouped two ways (docs/report.md, "Inputs and grouping"):
//   configuration = backend + contact model (+ the run's own backend-settings block, if any),
//   scene point   = the spec minus backend, contact_model, seed, description and backend settings,
// so the runs of one configuration at one scene point are the seeds (replicates) of that point.
// Runs under a directory named `work_precision` are set aside (`work_precision`): they are one scene
// on ladders of each backend's accuracy knobs, read only by the work-precision section.

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/scene_facts.h"

namespace shaker::report {

/// The statuses of a run that measured to the end: "ok", and "suspect" / "unsettled" (reported with
/// a warning). "unstable" (numerical failure) and anything else are skipped.
bool is_finished_status(const std::string& status);

struct RunRecord {
  std::filesystem::path file;  ///< .../result.json
  nlohmann::json result;
  std::string status, backend, contact_model, seed;
  int config = -1, point = -1;
  std::filesystem::path dir() const { return file.parent_path(); }
};

struct SkippedRun {
  std::filesystem::path file;
  std::string reason;
};

struct Configuration {
  std::string key, label;  ///< label e.g. "native/paper_linear", "box2d/box2d_rigid_impulse"
  std::string backend, contact_model;
  bool reference = false;  ///< the paper's model: native/paper_linear
};

struct ScenePoint {
  std::string key;       ///< canonical dump of `spec`
  nlohmann::json spec;   ///< the point's spec (without the configuration and seed keys)
  std::string name;      ///< P1, P2, ... in order of (W/d, H/d, a/d, f, μ_pw, μ_pp, e)
  std::string differing; ///< the spec fields that distinguish it from the other points
  SceneFacts facts;
};

class ResultSet {
 public:
  std::vector<std::filesystem::path> inputs;
  std::vector<RunRecord> runs;
  std::vector<SkippedRun> skipped;
  std::vector<Configuration> configs;  ///< the reference first, then by label
  std::vector<ScenePoint> points;
  int reference = -1;                  ///< index into configs, or -1 without native/paper_linear runs
  /// Finished runs under a `work_precision` directory (is_work_precision_path): not configurations
  /// or scene points (each knob setting would become one, and reach the tables and claims); only the
  /// work-precision section reads them. config and point stay -1.
  std::vector<RunRecord> work_precision;
  /// stability.json files of stability maps found among the inputs (their case runs are not read).
  std::vector<std::filesystem::path> stability_maps;
  std::size_t files_found = 0;

  /// Indices into `runs` of the seeds of (config, point), ordered by seed; empty when there are none.
  const std::vector<int>& runs_at(int config, int point) const;
  bool has(int config, int point) const { return !runs_at(config, point).empty(); }
  void add_cell(int config, int point, int run) { cells_[{config, point}].push_back(run); }
  std::vector<int>& cell(int config, int point) { return cells_[{config, point}]; }

 private:
  std::map<std::pair<int, int>, std::vector<int>> cells_;
};

/// True when a directory component of `file` (as found, not resolved) is named "work_precision".
bool is_work_precision_path(const std::filesystem::path& file);

/// Loads and groups. A missing input path is a SpecError; unreadable or unfinished records are listed
/// in `skipped`. Files under `exclude` (the report's own output) are ignored.
ResultSet load_result_set(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& exclude);

/// The scene-point key of a spec: the spec with the configuration and seed keys removed, and a
/// generated bed keyed by the resolved particle count of `record` (count and bed_depth_over_d meet).
nlohmann::json point_spec_of(const nlohmann::json& source, const nlohmann::json& record);

/// `spec` with the leaves at the given JSON pointers removed (the sweep families of the figures).
nlohmann::json without_paths(const nlohmann::json& spec, const std::vector<std::string>& pointers);

/// For each spec, "path=value, ..." of the leaves that are not the same in all specs.
std::vector<std::string> differing_leaves(const std::vector<nlohmann::json>& specs);

/// A configuration label as a file-name part: "native/paper_linear" -> "native_paper_linear".
std::string file_label(const std::string& label);

}  // namespace shaker::report
