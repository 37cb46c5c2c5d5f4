#include "bench/other_binary.h"

#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace shaker {

namespace {

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// A spec file that lives as long as the object.
class TempSpecFile {
 public:
  explicit TempSpecFile(const nlohmann::json& spec) {
    std::string pattern = (std::filesystem::temp_directory_path() / "shaker-bench-XXXXXX.json").string();
    int fd = mkstemps(pattern.data(), 5);
    if (fd < 0) throw std::runtime_error("bench --compare: cannot create a temporary spec file");
    close(fd);
    path_ = pattern;
    std::ofstream(path_) << spec.dump(1);
  }
  ~TempSpecFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

nlohmann::json bench_other_binary(const OtherBinaryBench& how, const nlohmann::json& spec) {
  TempSpecFile file(spec);
  std::string cmd = shell_quoted(how.binary) + " bench " + shell_quoted(file.path()) + " --backend " +
                    shell_quoted(how.backend) + " --threads " + std::to_string(how.threads) + " --cycles " +
                    std::to_string(how.cycles) + " --repeat " + std::to_string(how.repeats) + " --json" +
                    (how.allow_unstable ? " --allow-unstable" : "") + " </dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("bench --compare: cannot start " + how.binary);
  std::string out;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  if (status != 0)
    throw std::runtime_error("bench --compare: `" + cmd + "` exited with status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1));
  try {
    nlohmann::json j = nlohmann::json::parse(out);
    if (!j.contains("ns_per_particle_step")) throw std::runtime_error("no ns_per_particle_step");
    return j;
  } catch (const std::exception& e) {
    throw std::runtime_error("bench --compare: " + how.binary + " printed no bench JSON (" + e.what() + ")");
  }
}

}  // namespace shaker
