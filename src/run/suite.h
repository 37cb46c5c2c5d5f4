#pragma once
// An experiment suite (experiments/suite.json): the ordered list of experiments that
// `shaker run SUITE --out DIR` runs, each into DIR/<name>/, and the tiers that say how:
//
//   {"description": "...",
//    "experiments": [{"name": "friction"},                         spec: friction.json next to the suite
//                    {"name": "work_precision", "allow_unstable": true, "note": "why",
//                     "tiers": {"quick": {"backend": "native"}}}],  per-tier backend (unless --backend)
//    "tiers": {"full":  {"out": "../results/experiments", "report_out": "../results/report",
//                        "report_inputs": ["../results/baseline", "../results/stability"]},
//              "quick": {"out": "../runs/quick", "quiet": true, "sets": ["run.measure_cycles=2", ...]}}}
//
// The experiments' points run in one queue, the costliest first (run_planned, app/commands.h).
// Paths are relative to the suite file's folder. "out" and "report_out" are where a tier goes
// when --out is not given (with --out DIR: DIR and DIR/report); "report_inputs" are added to the
// tier's report inputs (after the output directory) when they exist. Finished points are skipped (as by any `shaker run`), so an
// interrupted suite resumes; each experiment's time (first point's start to last point's end) is
// appended to DIR/timings.tsv.
// Parsing is strict: every error is a SpecError naming the JSON pointer (or the flag).

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shaker {

struct SuiteTier {
  std::string name;
  std::vector<std::string> sets;  ///< json.path=value overrides of every experiment
  std::filesystem::path out, report_out;
  std::vector<std::filesystem::path> report_inputs;
  bool quiet = false;
};

struct SuiteExperiment {
  std::string name;
  std::filesystem::path spec;
  bool allow_unstable = false;
  std::map<std::string, std::string> tier_backend;  ///< tier name -> backend its points are run on
  std::map<std::string, std::vector<std::string>> tier_sets;  ///< tier name -> extra overrides (after the tier's)
};

struct Suite {
  std::filesystem::path file;
  std::vector<SuiteExperiment> experiments;
  std::vector<SuiteTier> tiers;
};

/// True for a suite rather than a scene spec: it has an "experiments" list.
bool is_suite(const nlohmann::json& j);

/// Reads a suite; `file` resolves its relative paths. Every experiment's spec file must exist.
Suite parse_suite(const nlohmann::json& j, const std::filesystem::path& file);

/// The tier named `name`; SpecError("--tier") naming the suite's tiers otherwise.
const SuiteTier& find_tier(const Suite& suite, const std::string& name);

/// The experiments named in `only` ("a,b"; empty: all), in the suite's order; SpecError("--only")
/// for a name the suite does not have.
std::vector<const SuiteExperiment*> select_experiments(const Suite& suite, const std::string& only);

/// One experiment of a suite run, as `shaker run` takes it.
struct ExperimentRun {
  std::string name;
  std::filesystem::path spec, out;
  std::vector<std::string> sets;
  std::string backend;  ///< empty: the spec's backends
  bool allow_unstable = false, quiet = false;
};

struct SuiteRunOptions {
  std::filesystem::path out;  ///< empty: the tier's "out"
  std::string tier = "full", only, backend;
  std::vector<std::string> sets;  ///< after the tier's
  bool report = true, quiet = false;
  bool dry_run = false;  ///< hooks.list only (it lists the points): no timings, no report
};

struct SuiteHooks {
  std::function<void(const ExperimentRun&)> list;  ///< a dry run: lists one experiment's points
  /// Runs every experiment's points in one queue (see run_planned in app/commands.h) and calls
  /// done(k, seconds) as experiment k's last point ends; returns the worst exit status.
  std::function<int(const std::vector<ExperimentRun>&, const std::function<void(std::size_t, double)>& done)> run;
  std::function<void(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out)> report;
  std::function<void(const std::string&)> log;   ///< one line per experiment; may be empty
};

/// Runs the selected experiments, all their points in one queue (hooks.run), and then (unless
/// options.report is false) the report.
/// Every experiment is checked (its spec loads, the overrides apply, the sweep expands) before any
/// runs. An experiment without a point on options.backend is skipped. Returns the worst exit
/// status of the experiments; the other experiments still run after one that failed numerically.
int run_suite(const Suite& suite, const SuiteRunOptions& options, const SuiteHooks& hooks);

}  // namespace shaker
