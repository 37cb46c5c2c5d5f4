// `shaker bench`: times the shaking bed over whole cycles from a warmed-up state, with and without
// the spec's observers, and prints ns per particle-step. A benchmark, not a test: numbers depend
// on the machine. One configuration prints the single-bench figures; several (a sweep's points,
// --variant sets, a --threads or --cpus list, --compare binaries) or --rounds are timed in
// alternating rounds (src/bench/bench_rounds.h); --work-precision writes the work-precision
// timing table (src/bench/work_precision_times.h).

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "backends/backend_table.h"
#include "app/cli.h"
#include "app/commands.h"
#include "bench/bed_bench.h"
#include "bench/bench_configurations.h"
#include "bench/bench_rounds.h"
#include "bench/cpu_pin.h"
#include "bench/work_precision_times.h"
#include "util/atomic_write.h"
#include "run/sweep.h"
#include "scene/scene_json.h"
#include "util/spec_error.h"

namespace shaker {

namespace {

bool progress_shown(const BenchArgs& a) { return !a.quiet && isatty(STDERR_FILENO); }

void emit(const BenchArgs& a, const nlohmann::json& out, const std::string& text) {
  if (!a.out.empty()) write_file_atomic(a.out, out.dump(2) + "\n");
  if (a.json)
    std::cout << out.dump(2) << "\n";
  else
    std::cout << text;
}

/// The single-configuration bench: its figures and text are what other tools parse.
int bench_one(const BenchArgs& a, const BenchConfiguration& c) {
  CpuPin pin(c.cpu);
  BedBench bed(c.scene, *c.backend, c.threads);
  std::vector<CycleTiming> bare, obs;
  for (int r = 0; r < a.repeat; ++r) {  // alternate, so a machine speed change hits both alike
    bare.push_back(bed.time_cycles(a.cycles, false));
    obs.push_back(bed.time_cycles(a.cycles, true));
  }
  const nlohmann::json out = bench_figures(bed, bare, obs, a.cycles, c.spec_file);
  const std::string text = format_bench_figures(out, bed.backend_name(), bed.particles(), bed.steps_per_cycle(), a.cycles, a.repeat, c.threads);
  emit(a, out, text);
  return kExitOk;
}

int bench_work_precision(const BenchArgs& a) {
  WorkPrecisionTimesOptions o;
  o.cycles = a.cycles;
  o.repeats = a.repeat;
  o.force = a.force;
  if (progress_shown(a)) o.log = [](const std::string& line) { std::cerr << line << "\n"; };
  WorkPrecisionTimesOutcome r = write_work_precision_times(a.work_precision, backend_table(), o);
  std::cout << "benched " << r.benched << " point(s), kept " << r.kept << ", skipped " << r.skipped << ": "
            << r.file.string() << "\n";
  return kExitOk;
}

}  // namespace

int command_bench(const BenchArgs& a) {
  if (!a.work_precision.empty()) {
    if (!a.spec.empty() || !a.variants.empty() || !a.compare.empty() || a.rounds > 0)
      throw SpecError("--work-precision", "times the points of its directory; give no spec, --variant, --compare or --rounds");
    return bench_work_precision(a);
  }
  if (a.force) throw SpecError("--force", "only with --work-precision");
  const std::string file = a.spec.empty() ? "experiments/baseline.json" : a.spec;
  BenchSelection sel;
  sel.sets = a.sets, sel.backend = a.backend, sel.variants = a.variants, sel.threads = a.threads, sel.cpus = a.cpus;
  sel.compare = a.compare;
  sel.allow_unstable = a.allow_unstable;
  std::vector<BenchConfiguration> configurations = bench_configurations(file, sel, find_backend);
  if (configurations.size() == 1 && a.rounds == 0) return bench_one(a, configurations.front());

  BenchRoundsOptions o;
  o.rounds = std::max(a.rounds, 1);
  o.repeats = a.rounds > 0 && !a.repeat_given ? 1 : a.repeat;  // rounds, not repeats, are the samples
  o.cycles = a.cycles;
  o.allow_unstable = a.allow_unstable;
  if (progress_shown(a))
    o.on_start = [&](int r, const BenchConfiguration& c) {
      std::cerr << "round " << r + 1 << "/" << o.rounds << ": " << c.label << "\n";
    };
  const nlohmann::json out = run_bench_rounds(configurations, o);
  emit(a, out, format_bench_rounds(out));
  return kExitOk;
}

}  // namespace shaker
