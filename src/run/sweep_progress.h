#pragma once
// A sweep's progress on stderr: "points 12/28 done (3 skipped), 2 running, elapsed 4m10s, ETA 6m"
// (the ETA from the points run so far), redrawn in place on a terminal, a plain line each time
// another 5 % of the points is done otherwise; silent with --quiet. Thread-safe.

#include <chrono>
#include <cstddef>
#include <mutex>

namespace shaker {

class SweepProgress {
 public:
  SweepProgress(std::size_t points, bool quiet);
  ~SweepProgress();
  void started();
  void finished(bool skipped);

 private:
  void draw();
  std::mutex m_;
  std::size_t total_, done_ = 0, skipped_ = 0, running_ = 0;
  bool quiet_, tty_, shown_ = false;
  int last_twentieth_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace shaker
