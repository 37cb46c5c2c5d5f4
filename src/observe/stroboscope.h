#pragma once
// Pairs consecutive stroboscopic (phase-0) frames into one-cycle displacements in the container
// frame: a particle's start is (x, y - y_container) at the start of cycle c, its end the same at the
// start of cycle c + 1 (the final frame, cycle = measure_cycles, closes the last cycle).

#include <cmath>
#include <vector>

#include "observe/observer.h"
#include "util/state_archive.h"

namespace shaker {

class Stroboscope {
 public:
  /// Call once per frame. For each particle with finite start and end, calls
  /// f(i, x0, y0, x1, y1); during the calls `cycle()` is the index of the cycle they span.
  /// Returns true when a pair was formed.
  template <class F>
  bool on_frame(const Frame& fr, F&& f) {
    if (fr.step_in_cycle != 0 || !fr.state) return false;
    const ParticleState& s = *fr.state;
    const bool pair = have_ && fr.cycle == cycle_ + 1 && s.size() == x_.size();
    if (pair) {
      pair_cycle_ = cycle_;
      for (std::size_t i = 0; i < s.size(); ++i) {
        const double x1 = s.x[i], y1 = s.y[i] - fr.container.y;
        if (std::isfinite(x_[i]) && std::isfinite(y_[i]) && std::isfinite(x1) && std::isfinite(y1))
          f(i, x_[i], y_[i], x1, y1);
      }
    }
    x_.resize(s.size()), y_.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) x_[i] = s.x[i], y_[i] = s.y[i] - fr.container.y;
    cycle_ = fr.cycle;
    have_ = true;
    return pair;
  }
  /// The cycle whose displacements the last pairing delivered.
  long cycle() const { return pair_cycle_; }
  bool started() const { return have_; }

  void persist(StateArchive& a) {
    a("x", x_), a("y", y_), a("cycle", cycle_), a("pair_cycle", pair_cycle_), a("have", have_);
  }
 private:
  std::vector<double> x_, y_;
  long cycle_ = -1, pair_cycle_ = -1;
  bool have_ = false;
};

}  // namespace shaker
