#pragma once
// Progress with rate and ETA on stderr: redrawn in place on a terminal, one plain line every 5 %
// otherwise; silent with --quiet or for runs shorter than a few seconds. The line names the phase
// (settling, warm-up, measuring) and, while measuring, the cycle.

#include <chrono>
#include <string>

namespace shaker {

class Progress {
 public:
  Progress(std::string label, long total, bool quiet);
  ~Progress();
  /// `done` of `total` steps; `phase` names what runs; `cycle` of `cycles` (1-based) while measuring.
  void update(long done, const char* phase = "", long cycle = 0, long cycles = 0);
  void finish();
  /// A run resumed from a checkpoint starts at `done`: the rate counts only the steps run here.
  void start_at(long done) { base_ = done; }

 private:
  std::string label_;
  long total_;
  bool quiet_, tty_, shown_ = false;
  int last_twentieth_ = -1;
  long base_ = 0;
  std::chrono::steady_clock::time_point start_, last_;
};

/// "1h02m", "3m05s", "42s": a duration as people read it.
std::string duration_text(double seconds);

}  // namespace shaker
