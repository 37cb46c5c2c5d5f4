// `shaker run SUITE`: the points of a suite's experiments (run/suite.h) in one queue (run_planned),
// then the report through command_report.

#include <algorithm>
#include <iostream>

#include "app/cli.h"
#include "app/commands.h"
#include "run/suite.h"
#include "scene/scene_json.h"
#include "util/spec_error.h"

namespace shaker {

int command_run_suite(const RunArgs& a) {
  if (!a.shard.empty()) throw SpecError("--shard", "not with a suite (shard an experiment's own spec)");
  if (a.seed) throw SpecError("--seed", "not with a suite (each experiment's spec names its seeds)");
  const Suite suite = parse_suite(load_json_file(a.spec), a.spec);
  SuiteRunOptions o;
  o.out = a.out_given ? std::filesystem::path(a.out) : std::filesystem::path();
  o.tier = a.tier.empty() ? "full" : a.tier;
  o.only = a.only;
  o.backend = a.backend;
  o.sets = a.sets;
  o.report = !a.no_report;
  o.quiet = a.quiet;
  o.dry_run = a.dry_run;
  SuiteHooks hooks;
  if (!a.quiet) hooks.log = [](const std::string& line) { std::cerr << line << "\n"; };
  const auto args_of = [&](const ExperimentRun& r) {
    RunArgs run;
    run.spec = r.spec.string();
    run.backend = r.backend;
    run.out = r.out.string();
    run.sets = r.sets;
    run.threads = a.threads;
    run.jobs = a.jobs;
    run.dry_run = a.dry_run;
    run.quiet = r.quiet;
    run.allow_unstable = r.allow_unstable || a.allow_unstable;
    run.checkpoint_every = a.checkpoint_every;
    run.no_settle_cache = a.no_settle_cache;
    run.save_state = a.save_state;
    return run;
  };
  hooks.list = [&](const ExperimentRun& r) { command_run(args_of(r)); };
  // One queue for the whole suite, the costliest points first: no CPU waits for an experiment's
  // last long point while another experiment's points are ready.
  hooks.run = [&](const std::vector<ExperimentRun>& runs, const std::function<void(std::size_t, double)>& done) {
    std::vector<PlannedRun> plans;
    for (const ExperimentRun& r : runs) plans.push_back(plan_run(args_of(r)));
    const bool quiet = std::all_of(runs.begin(), runs.end(), [](const ExperimentRun& r) { return r.quiet; });
    return run_planned(plans, a.jobs, quiet, done);
  };
  hooks.report = [](const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out) {
    ReportArgs report;
    for (const auto& p : inputs) report.dirs.push_back(p.string());
    report.out = out.string();
    command_report(report);
  };
  return run_suite(suite, o, hooks);
}

}  // namespace shaker
