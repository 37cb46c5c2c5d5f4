// shaker machine-time DIR... [--jobs N]: what the finished runs under the directories cost, per
// experiment and backend, what the settle cache and the stopping rule's shared warm-up save on
// them, and how long they take to answer on N CPUs (time_to_answer.h).

#include <cstdio>
#include <iostream>

#include "app/cli.h"
#include "app/commands.h"
#include "backends/backend_table.h"
#include "study/machine_time/machine_time.h"
#include "study/machine_time/time_to_answer.h"
#include "util/usable_cores.h"
#include "run/progress.h"

namespace shaker {

int command_machine_time(const MachineTimeArgs& a) {
  std::vector<std::filesystem::path> dirs(a.dirs.begin(), a.dirs.end());
  std::vector<std::string> exact;
  for (const auto& b : backend_table())
    if (b.exact_restart) exact.push_back(b.name);
  std::vector<std::string> skipped;
  const std::vector<MachineTimeRow> rows = machine_time(dirs, exact, &skipped);
  MachineTimeRow total;
  total.experiment = "total";
  auto hours = [](double s) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", s / 3600);
    return std::string(b);
  };
  auto minutes = [](double s) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", s / 60);
    return std::string(b);
  };
  auto pct = [](double part, double whole) {
    char b[32];
    std::snprintf(b, sizeof b, "%.0f %%", whole > 0 ? 100 * part / whole : 0.0);
    return std::string(b);
  };
  std::cout << "| experiment | backend | runs | rounds | settled beds | machine h | settling | warm-up | settle cache saves min | shared warm-up saves min | saved |\n"
            << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  auto print = [&](const MachineTimeRow& r) {
    const double saved = r.cache_saving_s + r.rounds_saving_s;
    std::cout << "| " << r.experiment << " | " << r.backend << " | " << r.runs << " | " << r.rounds << " | " << r.settled_beds << " | "
              << hours(r.machine_s) << " | " << pct(r.settle_s, r.machine_s) << " | " << pct(r.warmup_s, r.machine_s) << " | "
              << minutes(r.cache_saving_s) << " | " << minutes(r.rounds_saving_s) << " | " << pct(saved, r.machine_s) << " |\n";
  };
  for (const auto& r : rows) {
    print(r);
    total.runs += r.runs, total.rounds += r.rounds, total.settled_beds += r.settled_beds;
    total.machine_s += r.machine_s, total.settle_s += r.settle_s, total.warmup_s += r.warmup_s;
    total.cache_saving_s += r.cache_saving_s, total.rounds_saving_s += r.rounds_saving_s;
  }
  print(total);
  std::cout << "\nmachine h: the runs' wall time (every round of a stopping rule; runs that shared the cores count in full). "
               "settling, warm-up: their share, from the steps at each run's cost per step. "
               "saves: the settle cache (one settling per bed) and later rounds starting from the first round's warm-up, "
               "on a backend whose restart is exact.\n";
  const TimeToAnswer t = time_to_answer(rows, a.jobs > 0 ? a.jobs : usable_cores());
  std::cout << "\ntime to answer on " << t.cpus << " CPU(s), from the runs' recorded wall times, each queue costliest first: "
            << hours(t.by_experiment_s) << " h experiment after experiment (each its own queue), "
            << hours(t.one_queue_s) << " h with every experiment's runs in one queue (as `shaker run experiments/suite.json` runs them); " << hours(t.one_cpu_s)
            << " h on one CPU. A model of the schedule over measured durations (runs that shared the cores count at their recorded time).\n";
  if (!skipped.empty()) {
    std::cout << skipped.size() << " record(s) left out (not a run record this build reads), the first: " << skipped.front() << "\n";
  }
  return kExitOk;
}

}  // namespace shaker
