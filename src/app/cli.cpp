#include "app/cli.h"

#include <iostream>

#include <CLI/CLI.hpp>

#include "backends/backend_table.h"
#include "app/commands.h"
#include "app/precision_command.h"
#include "app/spec_reference.h"
#include "app/stability_command.h"
#include "util/build_info.h"
#include "util/numerical_error.h"
#include "util/spec_error.h"

namespace shaker {

int cli_main(int argc, char** argv) {
  CLI::App app{"shaker: simulate and compare vibrated granular beds (native soft-sphere DEM and Box2D)"};
  app.set_version_flag("--version", std::string("shaker ") + SHAKER_VERSION + " (" + git_describe() + ")");
  app.require_subcommand(1);
  app.footer("Exit status: 0 ok, 1 internal error, 2 bad input, 3 numerical failure detected.");

  std::vector<std::string> backend_names;
  for (const auto& b : backend_table()) backend_names.push_back(b.name);

  RunArgs run;
  auto* run_cmd = app.add_subcommand("run", "Run a scene or an experiment sweep and write result.json per point");
  run_cmd->add_option("spec", run.spec, "Spec file (JSON, SI units), or a suite of experiments (experiments/suite.json)")
      ->required();
  run_cmd->add_option("--backend", run.backend, "Backend, overriding the spec's (the backend switch)")
      ->check(CLI::IsMember(backend_names));
  auto* run_out = run_cmd->add_option("--out", run.out, "Output directory (a suite: default its tier's)")->capture_default_str();
  run_cmd->add_option("--set", run.sets, "Override a spec field: json.path=value (repeatable)");
  // Checked as text: converted to unsigned, "-1" would wrap to 18446744073709551615.
  const CLI::Validator non_negative(
      [](std::string& text) {
        return text.find('-') == std::string::npos ? std::string() : "must be >= 0 (0 to 9.007e15), got " + text;
      },
      "SEED >= 0");
  run_cmd->add_option("--seed", run.seed, "Seed, overriding the spec's (0 to 9.007e15)")->check(non_negative);
  run_cmd->add_option("--threads", run.threads, "Threads per run (native backend)")->check(CLI::Range(1, 256));
  run_cmd->add_option("--jobs", run.jobs, "Sweep points run in parallel (default: all cores)")->check(CLI::Range(1, 256));
  run_cmd->add_option("--shard", run.shard, "Run shard K/N of the sweep's points (K in 0..N-1)");
  run_cmd->add_option("--checkpoint-every", run.checkpoint_every,
                      "Write OUT/checkpoint.state every N cycles (warm-up and measured); a rerun continues from it")
      ->check(CLI::Range(1L, 1000000000L));
  run_cmd->add_option("--save-state", run.save_state,
                      "Keep the bed: settled (OUT/settled.state), final (OUT/final.state) or settled,final")
      ->check(CLI::IsMember({"settled", "final", "settled,final", "final,settled"}));
  run_cmd->add_flag("--no-settle-cache", run.no_settle_cache,
                    "A sweep settles every point itself (by default points that settle the same bed share one)");
  run_cmd->add_flag("--dry-run", run.dry_run, "List the sweep's points and exit");
  run_cmd->add_flag("--quiet", run.quiet, "No progress on stderr");
  run_cmd->add_flag("--allow-unstable", run.allow_unstable, "Run a time step above the stable bound");
  run_cmd->add_option("--tier", run.tier, "A suite's tier (default full)");
  run_cmd->add_option("--only", run.only, "A suite's experiments to run: name[,name...] (default: all)");
  run_cmd->add_flag("--no-report", run.no_report, "A suite: do not regenerate the report");

  ValidateArgs val;
  auto* val_cmd = app.add_subcommand("validate", "Check a spec: a summary of the scene, its derived numbers and warnings (--json: everything resolved)");
  val_cmd->add_option("spec", val.spec, "Spec file")->required();
  val_cmd->add_option("--set", val.sets, "Override a spec field: json.path=value (repeatable)");
  val_cmd->add_flag("--json", val.json, "Print the full resolved spec and every backend setting as JSON");
  val_cmd->add_option("--backend", val.backend, "Resolve for this backend only")->check(CLI::IsMember(backend_names));
  val_cmd->add_flag("--allow-unstable", val.allow_unstable, "Accept a time step above the stable bound, as run --allow-unstable does");

  BenchArgs bench;
  auto* bench_cmd = app.add_subcommand("bench", "Time the shaking bed: ns per particle-step (one configuration, or several in alternating rounds)");
  bench_cmd->add_option("spec", bench.spec, "Spec or sweep (default experiments/baseline.json); a sweep is timed point by point");
  bench_cmd->add_option("--backend", bench.backend, "Backend (default: the spec's)")->check(CLI::IsMember(backend_names));
  bench_cmd->add_option("--cycles", bench.cycles, "Measured cycles per repeat")->check(CLI::Range(1, 100000));
  auto* repeat_opt = bench_cmd->add_option("--repeat", bench.repeat, "Repeats (per round with --rounds: default 1)")
                         ->check(CLI::Range(1, 1000));
  bench_cmd->add_option("--threads", bench.threads, "Threads, or a list (1,2): one configuration each")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->check(CLI::Range(1, 256));
  bench_cmd->add_option("--set", bench.sets, "Override a spec field: json.path=value (repeatable)");
  bench_cmd->add_option("--variant", bench.variants,
                        "A configuration: overrides json.path=value[,json.path=value...] (repeatable)")
      ->allow_extra_args(false);
  bench_cmd->add_option("--cpus", bench.cpus, "Pin each configuration to each of these CPUs in turn (0,1)")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->check(CLI::Range(0, 4095));
  bench_cmd->add_option("--rounds", bench.rounds, "Alternating rounds of every configuration")->check(CLI::Range(1, 1000));
  bench_cmd->add_option("--compare", bench.compare,
                        "Another shaker binary, timed by its `bench --json` in the same rounds (repeatable)")
      ->allow_extra_args(false)
      ->check(CLI::ExistingFile);
  bench_cmd->add_option("--out", bench.out, "Also write the JSON to this file (atomically)");
  bench_cmd->add_option("--work-precision", bench.work_precision,
                        "Time every finished point of this work-precision directory into DIR/bench_times.json");
  bench_cmd->add_flag("--force", bench.force, "With --work-precision: re-time points already in bench_times.json");
  bench_cmd->add_flag("--json", bench.json, "Print the figures as JSON");
  bench_cmd->add_flag("--quiet", bench.quiet, "No progress on stderr");
  bench_cmd->add_flag("--allow-unstable", bench.allow_unstable, "Time a step above the stable bound (native) or the step guard (Box2D)");

  PrecisionArgs precision;
  auto* precision_cmd =
      app.add_subcommand("precision", "Contact-level work-precision: closed-form impacts on a ladder of time steps");
  precision_cmd->add_option("--backend", precision.backend, "Backend (default: every backend)")
      ->check(CLI::IsMember(backend_names));
  precision_cmd->add_option("--out", precision.out, "Output directory (contact_precision.csv)")->capture_default_str();
  precision_cmd->add_option("--repeat", precision.repeat, "Timed runs per case (the minimum is kept)")
      ->check(CLI::Range(1, 1000));
  precision_cmd->add_flag("--json", precision.json, "Print the figures as JSON");

  StabilityArgs stability;
  auto* stability_cmd = app.add_subcommand(
      "stability", "Stability map: run stress cases and classify each by oracles independent of the backend's guards");
  stability_cmd->add_option("spec", stability.spec, "Stability spec")->capture_default_str();
  stability_cmd->add_option("--out", stability.out, "Output directory")->capture_default_str();
  stability_cmd->add_option("--only", stability.only, "Comma-separated case names (default: every case)");
  stability_cmd->add_option("--jobs", stability.jobs, "Cases run in parallel (default: all cores)")->check(CLI::Range(1, 256));
  stability_cmd->add_flag("--dry-run", stability.dry_run, "List the cases and exit");
  stability_cmd->add_flag("--quiet", stability.quiet, "No progress on stderr");

  ReportArgs report;
  auto* report_cmd = app.add_subcommand("report", "Merge finished runs into an HTML/Markdown/CSV comparison report");
  report_cmd->add_option("dirs", report.dirs, "Run or sweep directories (searched for result.json)")->required();
  report_cmd->add_option("--out", report.out, "Report directory")->required();

  MachineTimeArgs mt;
  auto* mt_cmd = app.add_subcommand("machine-time", "What the finished runs cost, per experiment, and what the settle cache and shared warm-up save");
  mt_cmd->add_option("dirs", mt.dirs, "Result directories (searched for result.json)")->required()->check(CLI::ExistingDirectory);
  mt_cmd->add_option("--jobs", mt.jobs, "CPUs for the time to answer (default: the CPUs this process may use, as for run --jobs)")
      ->check(CLI::Range(1, 4096));

  StateArgs st;
  auto* st_cmd = app.add_subcommand("state", "What a state file holds (a saved bed or a checkpoint: docs/restart.md)");
  st_cmd->add_option("file", st.file, "State file (settled.state, final.state, checkpoint.state)")->required();
  st_cmd->add_flag("--json", st.json, "Everything as JSON");

  auto* ref_cmd = app.add_subcommand("spec-reference", "Print the spec reference (docs/spec_reference.md), generated from the loader");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    if (*run_cmd) {
      run.out_given = run_out->count() > 0;
      return command_run(run);
    }
    if (*val_cmd) return command_validate(val);
    if (*ref_cmd) {
      std::cout << spec_reference_markdown();
      return kExitOk;
    }
    if (*bench_cmd) {
      bench.repeat_given = repeat_opt->count() > 0;
      return command_bench(bench);
    }
    if (*report_cmd) return command_report(report);
    if (*mt_cmd) return command_machine_time(mt);
    if (*st_cmd) return command_state(st);
    if (*precision_cmd) return command_precision(precision);
    if (*stability_cmd) return command_stability(stability);
  } catch (const SpecError& e) {
    std::cerr << "shaker: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const NumericalError& e) {
    std::cerr << "shaker: numerical failure: " << e.what() << "\n";
    return kExitNumerical;
  } catch (const std::exception& e) {
    std::cerr << "shaker: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitInternal;
}

}  // namespace shaker
