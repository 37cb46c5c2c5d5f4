#include "app/commands.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include <unistd.h>

#include "backends/backend_table.h"
#include "app/cli.h"
#include "app/run_summary.h"
#include "run/point_lock.h"
#include "run/run.h"
#include "run/suite.h"
#include "run/sweep.h"
#include "run/sweep_progress.h"
#include "app/validate_summary.h"
#include "scene/default_notes.h"
#include "scene/plausibility.h"
#include "scene/scene_json.h"
#include "scene/strict_json.h"
#include "util/number_format.h"
#include "util/run_jobs.h"
#include "util/spec_error.h"
#include "util/usable_cores.h"

namespace shaker {

namespace {

nlohmann::json load_spec(const std::string& file, const std::vector<std::string>& sets) {
  nlohmann::json spec = load_json_file(file);
  for (const auto& s : sets) apply_override(spec, s);
  return spec;
}

/// Parses a point and checks everything that can be checked before running (the native time-step bound).
Scene prepare_scene(const SweepPoint& p, bool multi, bool allow_unstable) {
  try {
    Scene s = parse_scene(p.spec);
    s.allow_unstable = allow_unstable;
    find_backend(s.backend, "/backend").check_scene(s);  // e.g. the time-step bound
    return s;
  } catch (const SpecError& e) {
    if (!multi) throw;
    throw SpecError("point " + p.id + " " + e.path(), std::string(e.what()).substr(e.path().size() + 2));
  }
}

/// --out must be a directory this process can write, before anything runs: a file there, or a
/// directory it cannot create or write, would fail only once the first result is written.
void check_out_dir(const std::filesystem::path& out) {
  std::error_code ec;
  if (std::filesystem::exists(out, ec) && !std::filesystem::is_directory(out, ec))
    throw SpecError("--out", "\"" + out.string() + "\" exists and is not a directory");
  std::filesystem::create_directories(out, ec);
  if (ec) throw SpecError("--out", "cannot create the directory \"" + out.string() + "\": " + ec.message());
  if (::access(out.c_str(), W_OK | X_OK) != 0)
    throw SpecError("--out", "the directory \"" + out.string() + "\" is not writable");
}

bool finished(const std::filesystem::path& dir, const nlohmann::json& spec) {
  auto file = dir / "result.json";
  if (!std::filesystem::exists(file)) return false;
  try {
    nlohmann::json r = load_json_file(file.string());
    return r.contains("spec") && r["spec"]["source"] == spec && r.value("status", "") != "";
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

PlannedRun plan_run(const RunArgs& a) {
  PlannedRun plan;
  plan.args = a;
  nlohmann::json spec = load_spec(a.spec, a.sets);
  if (a.seed) {
    spec.erase("seeds");
    spec["seed"] = *a.seed;
  }
  plan.sweep = is_sweep(spec);
  plan.points = expand_sweep(spec, a.backend);
  if (plan.points.empty()) throw SpecError("--backend", "no point of the sweep uses backend \"" + a.backend + "\"");
  if (!a.shard.empty()) {
    // The whole text must be K/N: sscanf alone would take "0/2x" and "1/2/3".
    int k = -1, n = 0, used = 0;
    if (std::sscanf(a.shard.c_str(), "%d/%d%n", &k, &n, &used) != 2 || used != static_cast<int>(a.shard.size()) ||
        a.shard.find_first_not_of("0123456789/") != std::string::npos || n < 1 || k < 0 || k >= n)
      throw SpecError("--shard", "expected K/N with 0 <= K < N, got \"" + quoted_excerpt(a.shard) + "\"");
    std::vector<SweepPoint> mine;
    for (auto& p : plan.points)
      if (p.index % n == k) mine.push_back(p);
    plan.points.swap(mine);
  }
  // Validate every point before running any: bad input writes nothing.
  for (const auto& p : plan.points) plan.scenes.push_back(prepare_scene(p, plan.sweep, a.allow_unstable));
  // A point's cost for the queue's order: the backend's reference speed x particles x cycles.
  for (const Scene& s : plan.scenes) {
    const double cycles = s.vibration.active() ? s.run.warmup_cycles + (s.run.until.active() ? s.run.until.max_cycles : s.run.measure_cycles) : 1;
    plan.cost.push_back(find_backend(s.backend, "/backend").reference_ns_per_particle_step * s.particles.count * cycles);
  }
  return plan;
}

int run_planned(const std::vector<PlannedRun>& runs, int jobs_given, bool quiet,
                const std::function<void(std::size_t, double)>& run_done) {
  for (const PlannedRun& r : runs) check_out_dir(r.args.out);
  // Every point of every run, the costliest first (Box2D before native, larger beds and longer
  // runs first), so that with several jobs the last point to finish is a short one: the wall time
  // shrinks and no number changes (every point is independent). Equal costs keep the runs' order.
  struct Item {
    std::size_t run, point;
  };
  std::vector<Item> queue;
  std::size_t sweep_points = 0;
  bool any_sweep = false;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    for (std::size_t i = 0; i < runs[r].points.size(); ++i) queue.push_back({r, i});
    if (runs[r].sweep) sweep_points += runs[r].points.size(), any_sweep = true;
  }
  std::stable_sort(queue.begin(), queue.end(),
                   [&](const Item& x, const Item& y) { return runs[x.run].cost[x.point] > runs[y.run].cost[y.point]; });
  // Points in parallel on the cores this process may use (a Slurm task's CPUs, the affinity mask);
  // a single scene alone runs on one.
  int jobs = jobs_given > 0 ? jobs_given : usable_cores();
  if (!any_sweep) jobs = 1;
  jobs = std::min<int>(jobs, static_cast<int>(queue.size()));
  std::atomic<int> worst{kExitOk};
  std::mutex print;
  SweepProgress sweep_progress(sweep_points, quiet);
  // Each run's span: from its first point's start to its last point's end.
  using Clock = std::chrono::steady_clock;
  std::vector<std::size_t> left(runs.size());
  std::vector<Clock::time_point> first_start(runs.size(), Clock::time_point::max());
  for (std::size_t r = 0; r < runs.size(); ++r) left[r] = runs[r].points.size();
  const auto point_done = [&](std::size_t r) {
    std::lock_guard<std::mutex> lock(print);
    if (--left[r] == 0 && run_done) run_done(r, std::chrono::duration<double>(Clock::now() - first_start[r]).count());
  };
  run_jobs(queue.size(), jobs, [&](std::size_t k) {
    const PlannedRun& run = runs[queue[k].run];
    const RunArgs& a = run.args;
    const bool sweep = run.sweep;
    const std::size_t i = queue[k].point;
    const SweepPoint& p = run.points[i];
    const std::filesystem::path out = a.out;
    {
      std::lock_guard<std::mutex> lock(print);
      first_start[queue[k].run] = std::min(first_start[queue[k].run], Clock::now());
    }
    RunOptions opt;
    opt.threads = a.threads;
    opt.quiet = a.quiet || jobs > 1;
    opt.out_dir = sweep ? out / p.id : out;
    opt.label = sweep ? p.id : std::filesystem::path(a.spec).stem().string();
    opt.checkpoint_every = a.checkpoint_every;
    opt.save_settled = a.save_state.find("settled") != std::string::npos;
    opt.save_final = a.save_state.find("final") != std::string::npos;
    if (sweep && !a.no_settle_cache) opt.settle_cache = out / ".settle-cache";
    if (sweep && finished(opt.out_dir, p.spec)) {
      {
        std::lock_guard<std::mutex> lock(print);
        if (!a.quiet) std::cerr << "skip " << p.id << " (finished)\n";
      }
      sweep_progress.finished(true);
      return point_done(queue[k].run);
    }
    // Another process running this point (a second process on the same shard) keeps it.
    PointLock claim(opt.out_dir);
    if (sweep && !claim.held()) {
      {
        std::lock_guard<std::mutex> lock(print);
        if (!a.quiet) std::cerr << "skip " << p.id << " (running in process " << claim.holder() << ")\n";
      }
      sweep_progress.finished(true);
      return point_done(queue[k].run);
    }
    sweep_progress.started();
    const BackendEntry& entry = find_backend(run.scenes[i].backend, "/backend");
    if (!a.quiet) {
      for (const auto& w : plausibility_warnings(run.scenes[i])) {
        std::lock_guard<std::mutex> lock(print);
        std::cerr << "warning: " << (sweep ? p.id + ": " : "") << w.field << ": " << w.message << "\n";
      }
      auto ignored = entry.ignored_fields(run.scenes[i]);
      if (!ignored.empty()) {
        std::lock_guard<std::mutex> lock(print);
        std::cerr << "warning: " << (sweep ? p.id : a.spec) << ": the " << entry.name << " backend ignores " << ignored.size()
                  << " field(s) of the spec:";
        for (const auto& f : ignored) std::cerr << " " << f;
        std::cerr << " (listed in result.json ignored_fields)\n";
      }
    }
    RunOutcome r = run_scene(run.scenes[i], entry, opt);
    {
      std::lock_guard<std::mutex> lock(print);
      std::cout << summarize_result(sweep ? p.id : opt.out_dir.string(), r.result) << std::flush;
      if (r.exit_code > worst) worst = r.exit_code;
    }
    sweep_progress.finished(false);
    point_done(queue[k].run);
  });
  return worst;
}

int command_run(const RunArgs& a) {
  if (is_suite(load_json_file(a.spec))) return command_run_suite(a);
  if (!a.tier.empty() || !a.only.empty() || a.no_report)
    throw SpecError(!a.tier.empty() ? "--tier" : !a.only.empty() ? "--only" : "--no-report",
                    "only for a suite of experiments (a file with an \"experiments\" list), not for " + a.spec);
  const PlannedRun plan = plan_run(a);
  if (a.dry_run) {
    for (const auto& p : plan.points) std::cout << p.id << "\t" << p.values.dump() << "\n";
    std::cout << plan.points.size() << " point(s)\n";
    return kExitOk;
  }
  return run_planned({plan}, a.jobs, a.quiet, nullptr);
}

int command_validate(const ValidateArgs& a) {
  nlohmann::json spec = load_spec(a.spec, a.sets);
  const bool sweep = is_sweep(spec);
  std::vector<SweepPoint> points = expand_sweep(spec, a.backend);
  nlohmann::json out;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : points) {
    Scene s = prepare_scene(p, sweep, a.allow_unstable);
    nlohmann::json r;
    r["id"] = p.id;
    r["values"] = p.values;
    r["scene"] = scene_to_json(s);
    r["defaults_chosen"] = default_notes(p.spec, s);
    r["warnings"] = nlohmann::json::array();
    for (const auto& w : plausibility_warnings(s)) r["warnings"].push_back({{"field", w.field}, {"message", w.message}});
    for (const auto& b : backend_table()) {
      if (!a.backend.empty() && b.name != a.backend) continue;
      // The point's own backend must accept the scene (prepare_scene checked it); another backend
      // that would refuse it is a note, not an error: the spec does not run there.
      try {
        r["backends"][b.name] = b.describe(s);
        r["backends"][b.name]["ignored_fields"] = b.ignored_fields(s);
      } catch (const SpecError& e) {
        if (b.name == s.backend) throw;
        r["backends"][b.name] = {{"runs_here", false}, {"would_refuse", e.what()}};
      }
    }
    list.push_back(r);
  }
  if (a.json) {
    out = sweep ? nlohmann::json{{"points", list}} : list[0];
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << a.spec << ": valid, " << list.size() << (sweep ? " sweep points" : " scene") << "\n";
  std::cout << validate_point_summary(list[0], true);
  if (sweep) {
    std::cout << "every point (the first in full above)\n";
    double total = 0;
    for (const auto& r : list) {
      std::cout << validate_point_summary(r, false);
      total += estimate_run(r).seconds;
    }
    std::cout << "  all points: ~" << format_number(total / 60, "%.3g") << " min of one core at most\n";
  }
  std::cout << "the full resolved spec and every backend setting: shaker validate " << a.spec << " --json\n";
  return kExitOk;
}

}  // namespace shaker
