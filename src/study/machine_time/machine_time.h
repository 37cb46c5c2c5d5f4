#pragma once
// The machine time a set of finished runs cost, per experiment and backend, read from their
// records: the sum of the runs' wall times (every round of a stopping rule), how much of it went
// to settling and to warm-up (from the steps each took at the run's measured cost per step), and
// what the restart machinery saves on the same runs without changing a number: the settle cache
// (points of an experiment that settle the same bed) and the stopping rule's later rounds starting
// from the first round's warm-up. Only a backend with an exact restart saves anything.

#include <filesystem>
#include <string>
#include <vector>

namespace shaker {

struct MachineTimeRow {
  std::string experiment, backend;
  int runs = 0, rounds = 0;     ///< records, and the stopping rule's rounds in them (1 per plain run)
  int settled_beds = 0;         ///< distinct settled beds among the runs (settle cache keys)
  double machine_s = 0;         ///< the runs' wall time, every round
  double settle_s = 0;          ///< of it, settling (estimated from the steps at each run's cost per step)
  double warmup_s = 0;          ///< of it, warm-up
  double cache_saving_s = 0;    ///< settling the points of one bed once
  double rounds_saving_s = 0;   ///< later rounds starting from the first round's warm-up
  std::vector<double> run_s;    ///< each run's wall time, every round (s), in the records' order
};

/// Every result.json under the directories; the experiment is a record's first directory below
/// the one given (or that directory's own name for a single run). Records that cannot be read are skipped.
/// `exact_restart`: the names of the backends whose restart is exact (BackendEntry::exact_restart).
/// `skipped`, when given, gets the records left out and why (path: reason).
std::vector<MachineTimeRow> machine_time(const std::vector<std::filesystem::path>& dirs,
                                         const std::vector<std::string>& exact_restart,
                                         std::vector<std::string>* skipped = nullptr);

}  // namespace shaker
