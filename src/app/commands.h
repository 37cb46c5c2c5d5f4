#pragma once
// The subcommands of the CLI, each a function of its parsed arguments.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "run/sweep.h"
#include "scene/scene.h"

namespace shaker {

struct RunArgs {
  std::string spec, backend, out = "out", shard;
  std::vector<std::string> sets;
  std::optional<unsigned long long> seed;
  int threads = 1;
  int jobs = 0;
  bool dry_run = false, quiet = false, allow_unstable = false;
  long checkpoint_every = 0;     ///< cycles between checkpoints (0: none)
  std::string save_state;        ///< "settled", "final" or "settled,final"
  bool no_settle_cache = false;  ///< a sweep settles every point itself
  // A suite (experiments/suite.json) only:
  std::string tier, only;
  bool out_given = false, no_report = false;
};
struct ValidateArgs {
  std::string spec, backend;
  std::vector<std::string> sets;
  bool allow_unstable = false;
  bool json = false;  ///< the full resolved JSON instead of the summary
};
struct BenchArgs {
  std::string spec, backend;  ///< backend empty: each point's own (the spec's)
  std::vector<std::string> sets;
  std::vector<std::string> variants;  ///< each "a=1,b=2": one configuration per variant
  std::vector<int> threads = {1}, cpus;
  std::vector<std::string> compare;   ///< other shaker binaries, timed in the same rounds
  int cycles = 2, repeat = 3, rounds = 0;  ///< rounds 0: not given
  bool repeat_given = false;
  std::string out, work_precision;
  bool json = false, allow_unstable = false, force = false, quiet = false;
};

struct ReportArgs {
  std::vector<std::string> dirs;
  std::string out;
};

/// A scene, a sweep, or a suite of experiments (run/suite.h).
int command_run(const RunArgs&);

/// One `shaker run` of a spec, checked and expanded, ready to run: every point validated (bad input
/// throws SpecError before anything runs) and each point's cost for the queue's order.
struct PlannedRun {
  RunArgs args;
  bool sweep = false;
  std::vector<SweepPoint> points;
  std::vector<Scene> scenes;
  std::vector<double> cost;
};
PlannedRun plan_run(const RunArgs&);
/// The points of every run in one queue, the costliest first, `jobs` at a time (0: the usable
/// cores); each run into its own args.out, finished sweep points skipped. run_done(r, seconds), when
/// given, is called once run r's last point has ended, with the seconds since its first began.
/// Returns the worst exit status.
int run_planned(const std::vector<PlannedRun>& runs, int jobs, bool quiet,
                const std::function<void(std::size_t, double)>& run_done);
int command_run_suite(const RunArgs&);
int command_report(const ReportArgs&);
int command_validate(const ValidateArgs&);
int command_bench(const BenchArgs&);
struct MachineTimeArgs {
  std::vector<std::string> dirs;
  int jobs = 0;  ///< CPUs for the time to answer (0: the CPUs this process may use)
};
int command_machine_time(const MachineTimeArgs&);
struct StateArgs {
  std::string file;
  bool json = false;
};
int command_state(const StateArgs&);

}  // namespace shaker
