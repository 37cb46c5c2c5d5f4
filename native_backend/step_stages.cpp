// The stages of a native step, as named functions: kick-drift (first_half, second_half_kick), list
// maintenance (sort_if_due, sort_spatially, fail_at_rebuild), the force pass (prepare_forces,
// force_block, compute_forces) and the guards (end_step). step() runs them in that order on one
// thread; threaded_advance.cpp runs them on several. Time stepping is velocity Verlet
// (kick-drift-kick): second order, symplectic for the conservative part, one force evaluation per
// step; the dashpot and the tangential slip use the half-step velocity, so the slip integrated
// into the spring is exactly the displacement of the contact point over the step.

#include <algorithm>
#include <climits>
#include <cmath>

#include "contact/kernel_dispatch.h"
#include "native_backend/integrator.h"
#include "native_backend/native_backend_impl.h"
#include "native_backend/spatial_order.h"

#ifdef SHAKER_HAVE_OPENMP
#include <omp.h>
#endif

namespace shaker::native {

void NativeBackend::step() {
  if (threads_ > 1) return advance_threads(1, {});
  if (failure_) return;
  const bool moved = first_half(0, p_.size(), kick_pending_);  // no OpenMP runtime call on one thread
  kick_pending_ = false;
  t_ = static_cast<double>(++steps_) * plan_.dt;  // from the step count: no accumulated round-off
  if (moved) {
    inner_.release(nl_);  // its springs into the list before the list is renumbered or rebuilt
    sort_if_due();
    if (!nl_.build(p_.x, p_.y, p_.r)) return fail_at_rebuild();
  }
  compute_forces();
  end_step();
}

/// Kick (half step) and drift of particles [i0, i1), with the neighbour-list rebuild test in the
/// same sweep; with `pending`, the last step's deferred second half kick first; the forces are then
/// set to the next force pass's starting value (see kick_drift). Elementwise, so which thread
/// sweeps which particles cannot change a bit. True when one moved past skin/2.
bool NativeBackend::first_half(std::size_t i0, std::size_t i1, bool pending) {
  const double dt = plan_.dt, h = 0.5 * dt;
  const ParticleView p = p_.view();
  const double* xr = nl_.x_ref();
  const double* yr = nl_.y_ref();
  const double lim2 = nl_.rebuild_threshold2(), g = scene_.gravity;
  // The inner list's move test on one thread only (several threads screen the whole list): with
  // no list made yet, the whole list's reference and an infinite limit stand in.
  const bool inner = threads_ == 1 && !inner_.stale(nl_);
  const double* xs = inner ? inner_.x_ref() : xr;
  const double* ys = inner ? inner_.y_ref() : yr;
  const double lim_inner2 = inner ? inner_.remake_threshold2() : INFINITY;
  // Far from the neighbour list's rebuild, the inner list's test bounds the outer one (see
  // bounds_outer_move): the sweep makes only the inner test, and when that fires (a remake, about
  // one step in sixteen on the baseline) the outer test is made on its own, the same expression.
  const bool outer = !(inner && inner_.bounds_outer_move(lim2));
  const auto sweep = [&]<bool kPending, bool kSpin>() {
    return outer ? kick_drift<kPending, kSpin, true>(i0, i1, h, dt, p, g, xr, yr, lim2, xs, ys, lim_inner2)
                 : kick_drift<kPending, kSpin, false>(i0, i1, h, dt, p, g, xr, yr, lim2, xs, ys, lim_inner2);
  };
  int moved = rotation_ ? (pending ? sweep.template operator()<true, true>() : sweep.template operator()<false, true>())
                        : (pending ? sweep.template operator()<true, false>() : sweep.template operator()<false, false>());
  if (!outer && (moved & 2) && moved_past(i0, i1, p.x, p.y, xr, yr, lim2)) moved |= 1;
  if (moved & 2) inner_.moved();
  return (moved & 1) != 0;
}

void NativeBackend::apply_pending_kick() {
  if (!kick_pending_) return;
  kick_pending_ = false;
  second_half_kick(0, p_.size());
}

/// The second half kick of particles [i0, i1) with the current forces (elementwise: the threads'
/// split cannot change a bit).
void NativeBackend::second_half_kick(std::size_t i0, std::size_t i1) {
  const double h = 0.5 * plan_.dt;
  kick(i0, i1, h, p_.view());
  if (rotation_) kick_rotation(i0, i1, h, p_.view());
}

/// Every sort_interval rebuilds, re-sorts the arrays by space before the rebuild (the list is
/// renamed, then rebuilt), only from finite positions: a blown-up state is the build's to report.
void NativeBackend::sort_if_due() {
  if (scene_.native.sort_interval > 0 && nl_.rebuilds() % scene_.native.sort_interval == 0 &&
      std::all_of(p_.x.begin(), p_.x.end(), [](double v) { return std::isfinite(v); }) &&
      std::all_of(p_.y.begin(), p_.y.end(), [](double v) { return std::isfinite(v); }))
    sort_spatially();
}

void NativeBackend::sort_spatially() {
  const std::vector<std::int32_t> order = spatial_order(p_.x, p_.y, nl_.skin() + 2 * r_max_);
  const std::vector<std::int32_t> where = inverse_order(order);
  std::vector<double> scratch;
  for (auto* v : p_.all()) apply_order(*v, order, scratch);
  std::vector<ForceTorque> scratch_f;
  apply_order(p_.f, order, scratch_f);
  for (auto& v : wc_.xi) apply_order(v, order, scratch);
  for (auto& v : wc_.ft)
    if (!v.empty()) apply_order(v, order, scratch);
  std::vector<std::uint8_t> scratch8;
  apply_order(wc_.touching, order, scratch8);
  std::vector<std::int32_t> scratch32;
  apply_order(id_, order, scratch32);
  inner_.release(nl_);
  nl_.renumber(where);
  wall_candidates_.renumber(where);
  ++sorts_;
}

/// Between two guard checks the state blew up to non-finite positions: stop now, before a force
/// pass runs on a list that no longer describes the particles.
void NativeBackend::fail_at_rebuild() {
  NumericalFailure f;
  f.kind = "nan", f.step = steps_, f.value = NAN;
  f.message = "non-finite position at a neighbour-list rebuild (the state blew up between guard checks; time step too large?)";
  failure_ = f;
}

/// The serial part of a force pass: the container's geometry at t, the wall candidates, and (on
/// several threads) each thread's block of rows, made again after a rebuild or when the measured
/// balance calls for it.
void NativeBackend::prepare_forces() {
  g_.y_floor = motion_.y(t_);
  g_.v_wall = motion_.v(t_);
  g_.top = g_.y_floor + scene_.container.wall_height;
  g_t_ = t_;
  side_law_ = law_.pw;
  if (!scene_.materials.side_friction_phase.empty() && motion_.started()) {
    // The phase of the container's motion at t (y_c = a sin φ); friction only inside the windows.
    const double turns = (t_ - motion_.t_start()) / motion_.period();
    const double deg = 360.0 * (turns - std::floor(turns));
    bool on = false;
    for (const PhaseWindow& w : scene_.materials.side_friction_phase) on = on || w.contains(deg);
    if (!on) side_law_.mu = 0;
  }
  if (wall_candidates_.stale(nl_, g_)) wall_candidates_.select(p_, nl_, g_, wc_);
  loads_.clear();
  if (threads_ > 1) sched_.update(nl_, p_.size(), scene_.native.thread_split, steps_);
}

template <NormalModel N, DampingModel D, TangentialModel T, bool Clamp, bool Record>
void NativeBackend::force_block(int t) {
  const std::size_t n = p_.size();
  const double dt = plan_.dt;  // the forces start at (0, -g m, 0): see kick_drift
  ForceTorque* f = p_.f.data();
  if (threads_ == 1) {
    WallLoadSum sum{loads_};
    pair_hits_ = pair_forces<N, D, T, Clamp>(p_, inner_, law_.pp, dt, 0, n, {f}, touching_[0],
                                             {inner_.history().data(), 0, INT32_MAX});
    contacts_ = pair_hits_;
    contacts_ += wall_forces<N, D, T, Clamp, Record>(p_.view(), law_.pw, side_law_, g_, wc_, dt, wall_candidates_.index().data(), 0,
                                                     wall_candidates_.index().size(), sum);
    return;
  }
#ifdef SHAKER_HAVE_OPENMP
  // Runs inside a parallel region, on every thread. Thread t owns a block of rows and writes the
  // forces of those particles only, each contribution in the order one thread adds it: first the
  // share of the earlier blocks' rows that reach into the block (computed again here, a column of
  // the bed), then its own rows, skipping partners in later blocks (their threads add those). So
  // the same bits for any thread count and split. The springs of the rows that a later thread
  // reads are written to a copy until the barrier (gather_thread_results puts them in the list).
  const auto ut = static_cast<std::size_t>(t);
  const std::size_t r0 = sched_.row_split[ut], r1 = sched_.row_split[ut + 1], d = sched_.deferred_from[ut];
  const ForceBuffer out{f};
  if (sched_.earlier_from[ut] < r0)
    earlier_rows_forces<N, D, T, Clamp>(p_, nl_, law_.pp, dt, sched_.earlier_from[ut], r0, r1, out, touching_[ut]);
  std::vector<double>& history = nl_.history();
  const auto own_end = static_cast<std::int32_t>(r1);
  long contacts = pair_forces<N, D, T, Clamp, true>(p_, nl_, law_.pp, dt, r0, d, out, touching_[ut],
                                                    {history.data(), 0, own_end});
  if (d < r1) {  // only with a spring history (else d == r1)
    const std::int32_t k0 = nl_.row_start()[d], k1 = nl_.row_start()[r1];
    std::vector<double>& copy = sched_.deferred_xi[ut];
    copy.assign(history.begin() + k0, history.begin() + k1);
    contacts += pair_forces<N, D, T, Clamp, true>(p_, nl_, law_.pp, dt, d, r1, out, touching_[ut],
                                                  {copy.data(), k0, own_end});
  }
  sched_.clock[ut].entries += nl_.row_start()[r1] - nl_.row_start()[r0];
  // Walls of this block's particles (candidates are in ascending order).
  const std::int32_t* cand = wall_candidates_.index().data();
  const std::size_t nc = wall_candidates_.index().size();
  WallLoadLog& log = sched_.loads[ut];
  log.clear();
  const std::size_t w0 = static_cast<std::size_t>(std::lower_bound(cand, cand + nc, static_cast<std::int32_t>(r0)) - cand);
  const std::size_t w1 = static_cast<std::size_t>(std::lower_bound(cand, cand + nc, static_cast<std::int32_t>(r1)) - cand);
  contacts += wall_forces<N, D, T, Clamp, Record>(p_.view(), law_.pw, side_law_, g_, wc_, dt, cand, w0, w1, log);
  sched_.contacts[ut] = contacts;
#endif
}

/// The force pass's instantiation for the kernels, the clamp and the wall-load recording: picked
/// once per step (with_kernels), never per contact.
NativeBackend::ForceBlock NativeBackend::pick_force_block() const {
  return with_kernels(kernels_, [&]<NormalModel N, DampingModel D, TangentialModel T>() {
    return with_flag(law_.clamp, [&]<bool Clamp>() {
      return with_flag(record_, [&]<bool Record>() -> ForceBlock {
        return &NativeBackend::force_block<N, D, T, Clamp, Record>;
      });
    });
  });
}

void NativeBackend::compute_forces() {
  prepare_forces();
  if (threads_ == 1 && inner_.must_remake(nl_)) inner_.make(nl_, p_);
  const ForceBlock block = pick_force_block();
  if (threads_ == 1) {
    (this->*block)(0);
    return;
  }
#ifdef SHAKER_HAVE_OPENMP
#pragma omp parallel num_threads(threads_)
  (this->*block)(omp_get_thread_num());
  gather_thread_results();
#endif
}

/// After a threaded force pass: the deferred springs into the list, the threads' contact counts and
/// wall loads summed in thread order (ThreadSchedule::gather).
void NativeBackend::gather_thread_results() { contacts_ = sched_.gather(nl_, record_ ? &loads_ : nullptr); }

/// The second half kick with the new forces is deferred to the next step's first pass over the
/// particles (one sweep of the velocities a step instead of two). Whatever reads velocities
/// between steps gets them as if kicked: read_state adds the kick on the fly, and a guard step
/// kicks now.
void NativeBackend::end_step() {
  kick_pending_ = true;
  if (steps_ % scene_.native.guard_interval == 0) {
    apply_pending_kick();
    // On one thread the force pass's touching pairs are those of the whole state (see
    // TouchingSeparations); the kick moved no particle since.
    TouchingSeparations touching;
    if (threads_ == 1) {
      const TouchingPairs& tp = touching_[0];
      touching = {tp.i.data(), tp.j.data(), tp.dx.data(), tp.dy.data(), static_cast<std::size_t>(pair_hits_)};
    }
    if (auto f = check_guards(p_, nl_, g_, limits_, steps_, id_, threads_ == 1 ? &touching : nullptr)) failure_ = f;
  }
}

}  // namespace shaker::native
