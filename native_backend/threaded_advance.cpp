// The native step on several threads: one parallel region for a stretch of steps, the stages of
// step_stages.cpp on each thread's block of rows (ThreadSchedule), the next step's first half fused
// onto the force pass. The bits are those of step() after step() on one thread (docs/native.md,
// "Threads").

#include <algorithm>
#include <exception>

#include "native_backend/native_backend_impl.h"

#ifdef SHAKER_HAVE_OPENMP
#include <omp.h>
#endif

namespace shaker::native {

long NativeBackend::advance(long steps, const std::function<void()>& after_step) {
  if (threads_ == 1) return Backend::advance(steps, after_step);
  const long before = steps_;  // a step counts once begun, as step() counts it
  advance_threads(steps, after_step);
  return steps_ - before;
}

/// Several threads, one parallel region for all the steps (no fork and join a step). A step:
/// each thread's first half on its rows of the last force pass, a barrier, on a rebuild step the
/// list rebuild (the threads share its row scan), the force pass; then, unless it is the last step
/// or a guard step, the next step's first half fused onto the force pass (see first_half_fused),
/// a barrier, and one thread's serial tail: the deferred springs and the wall loads, the boundary
/// particles' first half, the guard, `after_step`, the next step's container (and, when due, a new
/// row split). Elementwise sweeps and a force pass whose bits do not depend on the split, so the
/// same bits as step() after step(), and as one thread; the fused step only saves a barrier and a
/// sweep of cold data, which is why `after_step` must not read the particles.
void NativeBackend::advance_threads(long steps, const std::function<void()>& after_step) {
#ifdef SHAKER_HAVE_OPENMP
  if (failure_ || steps <= 0) return;
  t_ = static_cast<double>(++steps_) * plan_.dt;
  prepare_forces();
  ForceBlock block = pick_force_block();
  bool stop = false, drifted = false;  // shared; written in single sections only
  const long guard = scene_.native.guard_interval;
  // An exception must not leave the parallel region (that terminates): kept, and rethrown after it.
  std::exception_ptr error;
  auto call = [&](const std::function<void()>& f) {
    if (!f || error) return;
    try {
      f();
    } catch (...) {
      error = std::current_exception();
    }
  };
#pragma omp parallel num_threads(threads_)
  {
    const int t = omp_get_thread_num();
    const auto ut = static_cast<std::size_t>(t);
    for (long s = 0; s < steps && !stop; ++s) {
      if (!drifted) {
        sched_.moved_flags(steps_)[ut] = first_half(sched_.row_split[ut], sched_.row_split[ut + 1], kick_pending_);
#pragma omp barrier
      }
      // The same on every thread, so all of them meet the single or none does.
      const std::uint8_t* moved = sched_.moved_flags(steps_);
      if (std::any_of(moved, moved + threads_, [](std::uint8_t m) { return m != 0; })) {
#pragma omp single
        sort_if_due();
        const bool built = nl_.build(p_.x, p_.y, p_.r);  // shared out among the threads
#pragma omp single
        {
          if (built) {
            prepare_forces();
          } else {
            fail_at_rebuild();
            kick_pending_ = false;  // the first half took it
            call(after_step);
            stop = true;
          }
        }  // an implicit barrier
        if (stop) break;
      }
      const double busy_from = omp_get_wtime();
      (this->*block)(t);
      const bool fuse = s + 1 < steps && steps_ % guard != 0;  // steps_ changes in the single below only
      if (fuse) sched_.moved_flags(steps_ + 1)[ut] = first_half_fused(t);
      sched_.clock[ut].busy_s += omp_get_wtime() - busy_from;
      const bool guard_step = steps_ % guard == 0;  // never fused
#pragma omp barrier
      if (guard_step) {  // each thread kicks and screens its rows (end_step on one thread)
        second_half_kick(sched_.row_split[ut], sched_.row_split[ut + 1]);
        sched_.screens[ut] = screen_guards(p_, nl_, g_, limits_, sched_.row_split[ut], sched_.row_split[ut + 1]);
#pragma omp barrier
      }
#pragma omp single
      {
        gather_thread_results();
        if (fuse) {
          sched_.moved_flags(steps_ + 1)[0] |= static_cast<std::uint8_t>(first_half_boundary());
          kick_pending_ = false;  // it went into the next step's first half
        } else if (guard_step) {
          kick_pending_ = false;
          GuardScreen screen;
          for (const GuardScreen& part : sched_.screens) screen.merge(part);
          if (auto f = decide_guards(screen, p_, nl_, g_, limits_, steps_, id_)) failure_ = f;
        } else {
          end_step();
        }
        drifted = fuse;
        ahead_ = fuse;
        call(after_step);
        ahead_ = false;
        if (failure_ || error) {
          stop = true;
        } else if (s + 1 < steps) {
          t_ = static_cast<double>(++steps_) * plan_.dt;
          prepare_forces();
          block = pick_force_block();  // after_step may have switched the wall-load recording
        }
      }  // an implicit barrier
    }
  }
  if (error) std::rethrow_exception(error);  // the particles may be a step ahead: do not go on
#else
  (void)steps, (void)after_step;
#endif
}

/// The next step's first half on this thread's rows, right after its force pass (the data still
/// in its core's cache, and no barrier between the two): all but the block's boundary particles,
/// whose positions and velocities other threads may still be reading.
bool NativeBackend::first_half_fused(int thread) {
  const auto ut = static_cast<std::size_t>(thread);
  std::size_t from = sched_.row_split[ut];
  bool moved = false;
  for (const std::int32_t b : sched_.boundary[ut]) {  // mostly consecutive: skip the empty gaps
    if (static_cast<std::size_t>(b) > from) moved |= first_half(from, static_cast<std::size_t>(b), true);
    from = static_cast<std::size_t>(b) + 1;
  }
  return first_half(from, sched_.row_split[ut + 1], true) | moved;
}

/// After the force pass's barrier: the boundary particles' first half (a column
/// or two of the bed per block, mostly consecutive: swept as runs).
bool NativeBackend::first_half_boundary() {
  bool moved = false;
  for (const auto& block : sched_.boundary)
    for (std::size_t a = 0, e; a < block.size(); a = e) {
      for (e = a + 1; e < block.size() && block[e] == block[e - 1] + 1;) ++e;
      moved |= first_half(static_cast<std::size_t>(block[a]), static_cast<std::size_t>(block[e - 1]) + 1, true);
    }
  return moved;
}

}  // namespace shaker::native
