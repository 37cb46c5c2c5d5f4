#include "run/sweep_progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>

#include "run/progress.h"

namespace shaker {

SweepProgress::SweepProgress(std::size_t points, bool quiet)
    : total_(points), quiet_(quiet || points < 2), tty_(::isatty(2) == 1), start_(std::chrono::steady_clock::now()) {}

SweepProgress::~SweepProgress() {
  if (shown_ && tty_) std::fprintf(stderr, "\n");
}

void SweepProgress::started() {
  std::lock_guard<std::mutex> lock(m_);
  ++running_;
  if (tty_) draw();
}

void SweepProgress::finished(bool skipped) {
  std::lock_guard<std::mutex> lock(m_);
  if (running_ > 0 && !skipped) --running_;
  ++done_;
  skipped_ += skipped;
  if (total_ == 0) return;  // not a sweep: nothing to show (and no fraction of zero points)
  const int twentieth = static_cast<int>(std::floor(20.0 * static_cast<double>(std::min(done_, total_)) / static_cast<double>(total_)));
  if (tty_ || twentieth > last_twentieth_) draw();
  last_twentieth_ = twentieth;
}

void SweepProgress::draw() {
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::size_t ran = done_ - skipped_;
  // Points per second of the points that ran (skipped ones cost nothing), over what is left.
  const double eta = ran > 0 ? elapsed / static_cast<double>(ran) * static_cast<double>(total_ - done_) : NAN;
  std::fprintf(stderr, "%spoints %zu/%zu done", tty_ ? "\r" : "", done_, total_);
  if (skipped_) std::fprintf(stderr, " (%zu skipped: finished before)", skipped_);
  std::fprintf(stderr, ", %zu running, elapsed %s, ETA %s%s", running_, duration_text(elapsed).c_str(),
               done_ == total_ ? "0s" : duration_text(eta).c_str(), tty_ ? "   " : "\n");
  std::fflush(stderr);
  shown_ = true;
}

}  // namespace shaker
