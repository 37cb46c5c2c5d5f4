#include "run/progress.h"

#include <cstdio>
#include <unistd.h>

namespace shaker {

Progress::Progress(std::string label, long total, bool quiet)
    : label_(std::move(label)), total_(total), quiet_(quiet), tty_(::isatty(2) == 1) {
  start_ = last_ = std::chrono::steady_clock::now();
}

Progress::~Progress() { finish(); }

void Progress::update(long done) {
  if (quiet_ || total_ <= 0) return;
  auto now = std::chrono::steady_clock::now();
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double since = std::chrono::duration<double>(now - last_).count();
  if (elapsed < 2.0 || since < (tty_ ? 0.5 : 10.0)) return;  // short runs stay quiet
  last_ = now;
  double frac = static_cast<double>(done) / static_cast<double>(total_);
  double rate = done / elapsed;
  double eta = rate > 0 ? (total_ - done) / rate : 0;
  std::fprintf(stderr, "%s%s %5.1f%%  %.3g steps/s  elapsed %.0fs  ETA %.0fs%s", tty_ ? "\r" : "", label_.c_str(),
               100 * frac, rate, elapsed, eta, tty_ ? "   " : "\n");
  std::fflush(stderr);
  shown_ = true;
}

void Progress::finish() {
  if (shown_ && tty_) std::fprintf(stderr, "\n");
  shown_ = false;
}

}  // namespace shaker
