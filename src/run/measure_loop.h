#pragma once
// The measured part of a run: whole cycles, each step followed by the observers' on_step, frames
// delivered at each observer's phases (see observer.h). Shared by `run` and `bench`, so the
// benchmark times exactly what a run does.

#include <memory>
#include <vector>

#include "backend/backend.h"
#include "observe/observer.h"

namespace shaker {

class MeasureLoop {
 public:
  MeasureLoop(Backend& backend, std::vector<std::unique_ptr<Observer>>& observers, long steps_per_cycle);
  /// Runs cycles first_cycle .. cycles - 1 (stops early on a numerical failure); then the final
  /// frame. `contacts`, when given, accumulates the backend's contact count per step. A run resumed
  /// from a checkpoint starts at the cycle after it.
  void run(long cycles, double* contacts = nullptr, void (*on_cycle)(void*, long) = nullptr, void* user = nullptr,
           long first_cycle = 0);

 private:
  void deliver_frames(long cycle, long step_in_cycle, bool final_frame);
  Backend& backend_;
  std::vector<std::unique_ptr<Observer>>& observers_;
  long spc_;
  bool loads_;
  std::vector<std::vector<long>> schedules_;
  ParticleState state_;
};

/// The observers' context for a scene on a backend (bed mass from the backend's particles).
RunContext make_run_context(const Scene& scene, const Backend& backend, long steps_per_cycle, double settled_height);

}  // namespace shaker
