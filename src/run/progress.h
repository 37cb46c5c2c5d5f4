#pragma once
// Progress with rate and ETA on stderr: redrawn in place on a terminal, a plain line every
// ~10 s otherwise; silent with --quiet or for runs shorter than a few seconds.

#include <chrono>
#include <string>

namespace shaker {

class Progress {
 public:
  Progress(std::string label, long total, bool quiet);
  ~Progress();
  void update(long done);
  void finish();

 private:
  std::string label_;
  long total_;
  bool quiet_, tty_, shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace shaker
