#include "support/test_support.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <sys/wait.h>

#include "run/suite.h"
#include "run/sweep.h"
#include "scene/scene_json.h"
#include "study/stability/stability_spec.h"

namespace shaker::test {

CommandResult run_shaker(const std::string& args) { return run_command(std::string("'") + SHAKER_EXE + "' " + args); }

CommandResult run_command(const std::string& command) {
  CommandResult r;
  std::string cmd = command + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) r.output.append(buf.data(), n);
  int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

CommandResult run_and_kill_when(const std::string& command, const std::string& ready, int polls, double poll_s,
                                double after_s) {
  return run_command("pid=$(mktemp); (" + command + " & echo $! > \"$pid\"; wait) & for i in $(seq 1 " +
                     std::to_string(polls) + "); do " + ready + " && break; sleep " + std::to_string(poll_s) +
                     "; done; sleep " + std::to_string(after_s) + "; kill -9 $(cat \"$pid\"); wait; rm -f \"$pid\"");
}

TempDir::TempDir() {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() / ("shaker_test_" + std::to_string(rd()) + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void write_json(const std::filesystem::path& file, const nlohmann::json& spec) {
  std::ofstream(file) << spec.dump(2);
}

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

std::filesystem::path source_dir() { return SHAKER_SOURCE_DIR; }

std::vector<std::pair<std::string, nlohmann::json>> experiment_scene_specs(const std::filesystem::path& file) {
  nlohmann::json j = load_json_file(file.string());
  std::vector<std::pair<std::string, nlohmann::json>> out;
  if (is_suite(j)) return out;  // a list of experiments, each a spec file of its own
  if (j.contains("base") && j.contains("cases")) {
    for (const auto& c : parse_stability_spec(j).cases) out.emplace_back(c.name, c.spec);
  } else {
    for (const auto& p : expand_sweep(j, "")) out.emplace_back(p.id, p.spec);
  }
  return out;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::optional<SpecError> spec_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SpecError& e) {
    return e;
  }
  return std::nullopt;
}

}  // namespace shaker::test
