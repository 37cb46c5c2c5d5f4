#pragma once
// How long a set of runs takes to answer on N CPUs, from their recorded wall times: each run is one
// job (a stopping rule's rounds run one after another), and a queue hands the costliest waiting run
// to the first free CPU, as a sweep orders its points. Two ways of running a study: experiment
// after experiment, each a queue of its own (a CPU idles while the last runs of an experiment
// finish), and all experiments' runs in one queue (as `shaker run experiments/suite.json` runs
// them, ordered there by the estimated cost, here by the recorded time). A model of the schedule
// over measured durations, not a measurement of one: runs recorded while they shared the cores
// count at their recorded (longer) time.

#include <vector>

#include "study/machine_time/machine_time.h"

namespace shaker {

/// The time until the last of `durations` (s) finishes on `cpus` CPUs, the costliest started
/// first, each on the CPU that frees first.
double costliest_first_makespan(std::vector<double> durations, int cpus);

struct TimeToAnswer {
  int cpus = 1;
  double one_cpu_s = 0;          ///< every run one after another (the machine time)
  double by_experiment_s = 0;    ///< experiment after experiment, each its own queue
  double one_queue_s = 0;        ///< every experiment's runs in one queue
};

/// From machine_time's rows: an experiment's runs are those of all its rows (its backends' points
/// share one sweep).
TimeToAnswer time_to_answer(const std::vector<MachineTimeRow>& rows, int cpus);

}  // namespace shaker
