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
#include "bench/bench_rounds.h"
#include "bench/cpu_pin.h"
#include "bench/work_precision_times.h"
#include "util/atomic_write.h"
#include "run/sweep.h"
#include "scene/scene_json.h"
#include "util/spec_error.h"

namespace shaker {

namespace {

/// "a=1,b=[2,3]" -> {"a=1", "b=[2,3]"}: commas inside brackets or braces belong to a value.
std::vector<std::string> split_variant(const std::string& v) {
  std::vector<std::string> parts(1);
  int depth = 0;
  for (char c : v) {
    depth += (c == '[' || c == '{') - (c == ']' || c == '}');
    if (c == ',' && depth == 0)
      parts.emplace_back();
    else
      parts.back() += c;
  }
  for (const auto& p : parts)
    if (p.find('=') == std::string::npos)
      throw SpecError("--variant", "expected json.path=value[,json.path=value...], got \"" + v + "\"");
  return parts;
}

bool progress_shown(const BenchArgs& a) { return !a.quiet && isatty(STDERR_FILENO); }

std::vector<BenchConfiguration> configurations_of(const BenchArgs& a, const std::string& file) {
  nlohmann::json base = load_json_file(file);
  for (const auto& s : a.sets) apply_override(base, s);
  const bool sweep = is_sweep(base);
  std::vector<SweepPoint> points = expand_sweep(base, a.backend);
  if (points.empty()) throw SpecError("--backend", "no point of the sweep uses backend \"" + a.backend + "\"");
  std::vector<std::string> variants = a.variants.empty() ? std::vector<std::string>{""} : a.variants;
  std::vector<int> cpus = a.cpus.empty() ? std::vector<int>{-1} : a.cpus;
  std::vector<std::string> binaries = {""};
  binaries.insert(binaries.end(), a.compare.begin(), a.compare.end());
  std::vector<BenchConfiguration> list;
  for (const auto& p : points)
    for (const auto& v : variants)
      for (int t : a.threads)
        for (int cpu : cpus)
          for (const auto& bin : binaries) {
            BenchConfiguration c;
            c.spec = p.spec;
            std::vector<std::string> sets = v.empty() ? std::vector<std::string>{} : split_variant(v);
            for (const auto& s : sets) apply_override(c.spec, s);
            c.spec_file = file;
            c.scene = parse_scene(c.spec);
            c.scene.allow_unstable = a.allow_unstable;  // creating the backend runs its time-step check
            c.backend = &find_backend(c.scene.backend, a.backend.empty() ? "/backend" : "--backend");
            c.threads = t;
            c.cpu = cpu;
            c.other_binary = bin;
            std::vector<std::string> label;
            if (sweep) {
              label.push_back(p.id);
              c.identity["point"] = p.id;
              c.identity["values"] = p.values;
            }
            if (!v.empty()) label.push_back(v);
            c.identity["sets"] = sets;
            if (a.threads.size() > 1) label.push_back("threads=" + std::to_string(t));
            if (cpu >= 0) label.push_back("cpu=" + std::to_string(cpu));
            c.identity["cpu"] = cpu >= 0 ? nlohmann::json(cpu) : nlohmann::json();
            if (!a.compare.empty()) label.push_back(bin.empty() ? "this binary" : bin);
            c.identity["binary"] = bin;
            for (const auto& part : label) c.label += (c.label.empty() ? "" : " ") + part;
            if (c.label.empty()) c.label = file;
            list.push_back(std::move(c));
          }
  return list;
}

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
  const int n = bed.particles();
  const long spc = bed.steps_per_cycle();
  const double bmin = out["ns_per_particle_step"]["min"], bmed = out["ns_per_particle_step"]["median"];
  const double omin = out["ns_per_particle_step_with_observers"]["min"];
  const double omed = out["ns_per_particle_step_with_observers"]["median"];
  std::string text;
  char line[512];
  std::snprintf(line, sizeof line, "shaker bench: %s backend, %d particles, %ld steps/cycle, %d cycles x %d repeats, %d thread(s)\n",
                bed.backend_name().c_str(), n, spc, a.cycles, a.repeat, c.threads);
  text += line;
  std::snprintf(line, sizeof line, "  ns per particle-step      min %.2f  median %.2f   (%.1f us/step, %.3f s per simulated cycle)\n",
                bmin, bmed, bmin * n / 1000, bmin * n * spc * 1e-9);
  text += line;
  std::snprintf(line, sizeof line, "  with the spec's observers min %.2f  median %.2f   (overhead %+.1f %%)\n", omin, omed,
                100 * (omin / bmin - 1));
  text += line;
  std::snprintf(line, sizeof line, "  contacts per particle-step %.4f, neighbour rebuilds per repeat %.1f (means over the repeats)\n",
                out["contacts_per_particle_step"].get<double>(), out["neighbour_rebuilds_per_repeat"].get<double>());
  text += line;
  if (out["memory_bytes_per_particle"].get<double>() > 0) {
    std::snprintf(line, sizeof line, "  memory %.0f bytes per particle\n", out["memory_bytes_per_particle"].get<double>());
    text += line;
  }
  std::snprintf(line, sizeof line, "  load average %s, build: %s\n",
                out["host"].value("load_average", nlohmann::json::array()).dump().c_str(), SHAKER_BUILD_FLAGS);
  text += line;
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
  std::vector<BenchConfiguration> configurations = configurations_of(a, file);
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
