#pragma once
// The subcommands of the CLI, each a function of its parsed arguments.

#include <optional>
#include <string>
#include <vector>

namespace shaker {

struct RunArgs {
  std::string spec, backend, out = "out", shard;
  std::vector<std::string> sets;
  std::optional<unsigned long long> seed;
  int threads = 1;
  int jobs = 0;
  bool dry_run = false, quiet = false, allow_unstable = false;
};
struct ValidateArgs {
  std::string spec, backend;
  std::vector<std::string> sets;
};
struct BenchArgs {
  std::string spec, backend = "native";
  std::vector<std::string> sets;
  int cycles = 2, repeat = 3, threads = 1;
  bool json = false, allow_unstable = false;
};

struct ReportArgs {
  std::vector<std::string> dirs;
  std::string out;
};

int command_run(const RunArgs&);
int command_report(const ReportArgs&);
int command_validate(const ValidateArgs&);
int command_bench(const BenchArgs&);

}  // namespace shaker
