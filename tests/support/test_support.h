#pragma once
// Shared helpers for the tests: running the shaker executable, temporary directories, small scenes.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "util/spec_error.h"

namespace shaker::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs the built shaker executable with `args` (a shell-quoted string).
CommandResult run_shaker(const std::string& args);
/// Runs a shell command line.
CommandResult run_command(const std::string& command);
/// Starts `command` in the background, polls the shell test `ready` every `poll_s` seconds (at most
/// `polls` times), waits `after_s` more, then kills the command with SIGKILL: a process killed midway.
CommandResult run_and_kill_when(const std::string& command, const std::string& ready, int polls, double poll_s,
                                double after_s = 0);

/// A fresh, empty directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
 private:
  std::filesystem::path path_;
};

/// Writes `spec` as JSON to `file`.
void write_json(const std::filesystem::path& file, const nlohmann::json& spec);
nlohmann::json read_json(const std::filesystem::path& file);
/// The whole file as text (empty when it cannot be read).
std::string read_text(const std::filesystem::path& file);

/// The repository's source directory (for experiments/*.json).
std::filesystem::path source_dir();

/// Every scene spec a file in experiments/ holds: the points of a run spec (sweeps expanded), or the
/// cases of the stability spec (base + case overrides), each with a label for messages.
std::vector<std::pair<std::string, nlohmann::json>> experiment_scene_specs(const std::filesystem::path& file);

/// The SpecError that `f` throws, or nothing when it returns (for a refusal's path and message).
std::optional<SpecError> spec_error_of(const std::function<void()>& f);

}  // namespace shaker::test
