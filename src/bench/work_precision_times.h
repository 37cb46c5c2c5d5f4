#pragma once
// The work axis of the report's bed-level work-precision section (docs/work_precision.md): every
// finished point of a work-precision experiment directory benched on its own backend, one point at
// a time (parallel benches would slow each other), into DIR/bench_times.json:
//   {"generator", "definition", "points": {"<point dir relative to DIR>": {"backend",
//     "s_per_simulated_cycle", "steps_per_cycle", "dt_s", "particles", "cycles_per_repeat",
//     "repeats", "load_average", "measured_at", "bench": <shaker bench --json figures>}}}
// An entry whose bench measured no contacts has "failed" instead of s_per_simulated_cycle (the
// report then uses the run's wall time). The file is rewritten atomically after every point, so an
// interrupted pass keeps what it measured and the next resumes.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "backend/backend.h"

namespace shaker {

struct WorkPrecisionTimesOptions {
  int cycles = 2, repeats = 3;
  bool force = false;  ///< re-time points already in the file (default: keep them)
  /// One line per point (timed, skipped, refused); may be empty.
  std::function<void(const std::string&)> log;
};

struct WorkPrecisionTimesOutcome {
  int benched = 0, kept = 0, skipped = 0;
  std::filesystem::path file;
};

/// Times the points under `dir` (every result.json outside a report/ folder, in path order). A point
/// whose run did not finish (status other than ok, suspect, unsettled), or whose bench a guard stops,
/// is skipped. Throws SpecError("--work-precision") when `dir` is not a directory.
WorkPrecisionTimesOutcome write_work_precision_times(const std::filesystem::path& dir,
                                                     const std::vector<BackendEntry>& backends,
                                                     const WorkPrecisionTimesOptions& options);

}  // namespace shaker
