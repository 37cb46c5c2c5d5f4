#include "study/machine_time/time_to_answer.h"

#include <algorithm>
#include <functional>
#include <map>
#include <queue>

namespace shaker {

double costliest_first_makespan(std::vector<double> durations, int cpus) {
  std::sort(durations.begin(), durations.end(), std::greater<>());
  // Each CPU's time when it frees; the smallest on top.
  std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
  for (int c = 0; c < std::max(cpus, 1); ++c) free_at.push(0.0);
  double end = 0;
  for (double d : durations) {
    const double t = free_at.top() + d;
    free_at.pop();
    free_at.push(t);
    end = std::max(end, t);
  }
  return end;
}

TimeToAnswer time_to_answer(const std::vector<MachineTimeRow>& rows, int cpus) {
  TimeToAnswer t;
  t.cpus = std::max(cpus, 1);
  std::map<std::string, std::vector<double>> by_experiment;
  std::vector<double> all;
  for (const MachineTimeRow& r : rows) {
    auto& runs = by_experiment[r.experiment];
    runs.insert(runs.end(), r.run_s.begin(), r.run_s.end());
    all.insert(all.end(), r.run_s.begin(), r.run_s.end());
  }
  for (double d : all) t.one_cpu_s += d;
  for (const auto& [name, runs] : by_experiment) t.by_experiment_s += costliest_first_makespan(runs, t.cpus);
  t.one_queue_s = costliest_first_makespan(all, t.cpus);
  return t;
}

}  // namespace shaker
