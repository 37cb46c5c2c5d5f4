#include "run/progress.h"

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace shaker {

std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0 || s > 1e9) return "?";  // also no rounding beyond a long
  char b[32];
  const long t = std::lround(s);
  if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  else if (t >= 60) std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(b, sizeof b, "%lds", t);
  return b;
}

Progress::Progress(std::string label, long total, bool quiet)
    : label_(std::move(label)), total_(total), quiet_(quiet), tty_(::isatty(2) == 1) {
  start_ = last_ = std::chrono::steady_clock::now();
}

Progress::~Progress() { finish(); }

void Progress::update(long done, const char* phase, long cycle, long cycles) {
  if (quiet_ || total_ <= 0) return;
  auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since = std::chrono::duration<double>(now - last_).count();
  const double frac = static_cast<double>(done) / static_cast<double>(total_);
  const int twentieth = static_cast<int>(std::floor(20 * frac));
  // Short runs stay quiet; a terminal is redrawn twice a second, a log gets a line every 5 %.
  if (elapsed < 2.0 || (tty_ ? since < 0.5 : twentieth <= last_twentieth_)) return;
  last_ = now, last_twentieth_ = twentieth;
  const double rate = static_cast<double>(done - base_) / elapsed;
  const double eta = rate > 0 ? (total_ - done) / rate : NAN;
  char cyc[48] = "";
  if (cycles > 0) std::snprintf(cyc, sizeof cyc, "  cycle %ld/%ld", cycle, cycles);
  std::fprintf(stderr, "%s%s  %s%s  %5.1f%%  %.3g steps/s  elapsed %s  ETA %s%s", tty_ ? "\r" : "", label_.c_str(),
               phase, cyc, 100 * frac, rate, duration_text(elapsed).c_str(), duration_text(eta).c_str(),
               tty_ ? "   " : "\n");
  std::fflush(stderr);
  shown_ = true;
}

void Progress::finish() {
  if (shown_ && tty_) std::fprintf(stderr, "\n");
  shown_ = false;
}

}  // namespace shaker
