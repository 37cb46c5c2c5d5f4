// The native soft-sphere DEM backend: the adapter from the common scene to the hot arrays, and
// the step. Time stepping is velocity Verlet (kick-drift-kick): second order, symplectic for the
// conservative part, one force evaluation per step; the dashpot and the tangential slip use the
// half-step velocity, so the slip integrated into the spring is exactly the displacement of the
// contact point over the step.

#include "native_backend/native_backend.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "contact/contact_law.h"
#include "contact/kernel_dispatch.h"
#include "native_backend/force_pass.h"
#include "native_backend/integrator.h"
#include "native_backend/neighbour_list.h"
#include "native_backend/particle_arrays.h"
#include "native_backend/runtime_guard.h"
#include "native_backend/spatial_order.h"
#include "native_backend/wall_candidates.h"
#include "scene/container_motion.h"
#include "scene/packing.h"
#include "util/spec_error.h"

#ifdef SHAKER_HAVE_OPENMP
#include <omp.h>
#endif

namespace shaker {
namespace native {
namespace {

class NativeBackend final : public Backend {
 public:
  NativeBackend(const Scene& s, int threads);

  std::string name() const override { return "native"; }
  double dt() const override { return plan_.dt; }
  double time() const override { return t_; }
  long steps_taken() const override { return steps_; }
  void start_vibration() override { motion_.start(t_); }
  void step() override;
  long advance(long steps, const std::function<void()>& after_step) override;
  const NumericalFailure* failure() const override { return failure_ ? &*failure_ : nullptr; }
  void read_state(ParticleState& out) const override;
  ContainerState container() const override { return {motion_.y(t_), motion_.v(t_)}; }
  void record_wall_loads(bool on) override { record_ = on; loads_.clear(); }
  const WallLoads& wall_loads() const override { return loads_; }
  nlohmann::json active() const override;
  long contact_count() const override { return contacts_; }
  long neighbour_rebuilds() const override { return nl_.rebuilds(); }

 private:
  /// One thread's share of the force pass (all of it on one thread); chosen once per step for
  /// the resolved roles, never per contact.
  using ForceBlock = void (NativeBackend::*)(int thread);
  void compute_forces();
  void prepare_forces();
  void gather_thread_results();
  void split_rows();
  bool rebalance_due();
  void sort_if_due();
  void fail_at_rebuild();
  void sort_spatially();
  void apply_pending_kick();
  void second_half_kick(std::size_t i0, std::size_t i1);
  bool first_half(std::size_t i0, std::size_t i1, bool pending);
  bool first_half_fused(int thread);
  bool first_half_boundary();
  void mark_boundary();
  void end_step();
  void advance_threads(long steps, const std::function<void()>& after_step);  // see advance
  ForceBlock pick_force_block() const;
  template <NormalModel N, DampingModel D, TangentialModel T, bool Clamp, bool Record>
  void force_block(int thread);

  Scene scene_;
  ResolvedContact law_;
  TimeStepPlan plan_;
  ContainerMotion motion_;
  ParticleArrays p_;
  NeighbourList nl_;
  WallContacts wc_;
  WallCandidates wall_candidates_;
  WallGeometry g_;
  GuardLimits limits_;
  WallLoads loads_;
  /// The sub-models the force pass runs: the law's, with the tangential one "none" when no pair
  /// type has friction. Its tangential row decides the history kept.
  ContactModel kernels_;
  bool rotation_ = true;        ///< false when nothing can apply a torque
  bool record_ = false;
  bool kick_pending_ = false;   ///< the last step's second half kick is still to be applied (see step)
  int threads_ = 1;
  std::vector<WallLoadLog> thread_loads_;      ///< per thread (threads > 1), summed in thread order
  std::vector<long> thread_contacts_;
  std::vector<GuardScreen> thread_screens_;    ///< per thread, its rows' guard screen on a guard step
  /// Per thread, whether its first half moved a particle past skin/2: two sets, by the parity of
  /// the step the first half belongs to. A thread fusing the next step's first half writes while
  /// a slower one may still read this step's flags (see advance_threads).
  std::vector<std::uint8_t> thread_moved_;
  std::uint8_t* moved_flags(long step) { return thread_moved_.data() + (step & 1) * threads_; }
  std::vector<std::uint8_t> boundary_mark_;  ///< mark_boundary's per-particle flags
  std::vector<TouchingPairs> touching_;        ///< per-thread scratch of the pair pass
  std::vector<std::size_t> row_split_;
  /// Per thread, the first of the earlier rows whose pairs reach into its block (row_split_[t]
  /// when none): it adds their share to its particles itself (earlier_rows_forces).
  std::vector<std::size_t> earlier_from_;
  /// Per thread, the first of its rows that a later thread reads for earlier_rows_forces: their
  /// new springs go to deferred_xi_ during the force pass (the later thread reads the old ones) and
  /// into the list after its barrier.
  std::vector<std::size_t> deferred_from_;
  std::vector<std::vector<double>> deferred_xi_;
  /// Per thread, its block's particles that another thread reads in the force pass (partners of
  /// an earlier block's rows, rows with a partner in a later block), ascending: a fused first half
  /// leaves them out, and they are swept after the barrier.
  std::vector<std::vector<std::int32_t>> boundary_;
  /// Measured balance (threads > 1): each thread's share of the list entries, and its busy time
  /// and entries over the current window. The split follows the threads' speed; the bits do not
  /// depend on it.
  struct alignas(64) ThreadClock {
    double busy_s = 0, entries = 0;
  };
  std::vector<double> share_;
  std::vector<ThreadClock> clock_;
  long window_end_ = 0;  ///< the step that ends the current balance window
  long resplits_ = 0;
  bool ahead_ = false;                         ///< inside advance: the particles are already in the next step
  long split_build_ = -1;                      ///< NeighbourList::rebuilds() the row split was made for
  std::vector<std::int32_t> id_;               ///< spawn id of each slot (the arrays are re-sorted)
  long sorts_ = 0;
  double r_max_ = 0;                           ///< largest radius (m): the sort's cell is 2 r_max + skin
  double t_ = 0;
  long steps_ = 0;
  long contacts_ = 0;
  std::optional<NumericalFailure> failure_;
};

NativeBackend::NativeBackend(const Scene& s, int threads)
    : scene_(s),
      law_(resolve_contact(s)),
      plan_(plan_time_step(s, law_)),
      motion_(s.vibration),
      nl_(s.native.skin_over_d * s.particles.d_mean(), false),
      threads_(std::clamp(threads, 1, 64)) {
#ifndef SHAKER_HAVE_OPENMP
  threads_ = 1;  // built without OpenMP: recorded as 1 in active()
#endif
  touching_.resize(static_cast<std::size_t>(threads_));
  // Leave out what the scene does not need: no history without friction, no rotation without torque.
  kernels_ = law_.model;
  if (law_.pp.mu == 0 && (law_.pw.mu == 0 || !s.container.present))
    kernels_ = law_.model.with_tangential(TangentialModel::None);
  rotation_ = kernels_.applies_torque();
  const bool history = kernels_.keeps_history();
  if (kernels_.history_size > 1)  // the list and the wall contacts keep one double per contact
    throw std::logic_error("native backend: tangential history of more than one double is not stored");
  nl_ = NeighbourList(s.native.skin_over_d * s.particles.d_mean(), history);

  check_native_time_step(s, law_);  // the law resolved once (a Hertz calibration takes ~1 s)

  auto init = initial_particles(s);
  const std::size_t n = init.size();
  p_.resize(n);
  id_.resize(n);
  for (std::size_t i = 0; i < n; ++i) id_[i] = static_cast<std::int32_t>(i);
  const double inertia_factor = s.particles.inertia == Inertia::Disc ? 0.125 : 0.1;
  double ke0 = 0, mass = 0, top = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& q = init[i];
    double m = sphere_mass(s.particles.density, q.d);
    p_.x[i] = q.x, p_.y[i] = q.y, p_.vx[i] = q.vx, p_.vy[i] = q.vy, p_.w[i] = q.omega;
    p_.r[i] = 0.5 * q.d, p_.m[i] = m, p_.inv_m[i] = 1 / m, p_.inv_I[i] = 1 / (inertia_factor * m * q.d * q.d);
    ke0 += 0.5 * m * (q.vx * q.vx + q.vy * q.vy) + 0.5 * inertia_factor * m * q.d * q.d * q.omega * q.omega;
    mass += m;
    top = std::max(top, q.y + 0.5 * q.d);
    r_max_ = std::max(r_max_, 0.5 * q.d);
  }
  if (history)
    for (auto& v : wc_.xi) v.assign(n, 0.0);
  wc_.touching.assign(n, 0);
  g_.floor = s.container.present && s.container.floor;
  g_.left = s.container.present && s.container.left;
  g_.right = s.container.present && s.container.right;
  g_.width = s.container.width;
  double aw = s.vibration.amplitude * 2 * M_PI * s.vibration.frequency;
  limits_.max_overlap_fraction = s.native.max_overlap_fraction;
  limits_.ke_factor = s.native.ke_blowup_factor;
  limits_.dt = plan_.dt;
  limits_.energy_scale = ke0 + 0.5 * mass * aw * aw + mass * s.gravity * std::max(top, s.particles.d_mean());
  if (threads_ > 1) {
    thread_loads_.resize(static_cast<std::size_t>(threads_));
    thread_screens_.resize(static_cast<std::size_t>(threads_));
    deferred_xi_.resize(static_cast<std::size_t>(threads_));
    share_.assign(static_cast<std::size_t>(threads_), 1.0 / threads_);
    clock_.resize(static_cast<std::size_t>(threads_));
    thread_contacts_.assign(static_cast<std::size_t>(threads_), 0);
    thread_moved_.assign(2 * static_cast<std::size_t>(threads_), 0);
  }
  if (!nl_.build(p_.x, p_.y, p_.r)) throw SpecError("/particles", "non-finite initial particle position");
  if (s.native.sort_interval > 0) {
    sort_spatially();
    nl_.build(p_.x, p_.y, p_.r);
  }
  for (std::size_t i = 0; i < n; ++i) p_.fx[i] = 0, p_.fy[i] = -s.gravity * p_.m[i], p_.tq[i] = 0;  // see kick_drift
  compute_forces();  // forces at t = 0 for the first half kick
}

template <NormalModel N, DampingModel D, TangentialModel T, bool Clamp, bool Record>
void NativeBackend::force_block(int t) {
  const std::size_t n = p_.size();
  const double dt = plan_.dt;  // the forces start at (0, -g m, 0): see kick_drift
  double* fx = p_.fx.data();
  double* fy = p_.fy.data();
  double* tq = p_.tq.data();
  if (threads_ == 1) {
    WallLoadSum sum{loads_};
    contacts_ = pair_forces<N, D, T, Clamp>(p_, nl_, law_.pp, dt, 0, n, {fx, fy, tq}, touching_[0],
                                         {nl_.history().data(), 0, INT32_MAX});
    contacts_ += wall_forces<N, D, T, Clamp, Record>(p_, law_.pw, g_, wc_, dt, wall_candidates_.index().data(), 0,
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
  const std::size_t r0 = row_split_[ut], r1 = row_split_[ut + 1], d = deferred_from_[ut];
  const ForceBuffer out{fx, fy, tq};
  if (earlier_from_[ut] < r0)
    earlier_rows_forces<N, D, T, Clamp>(p_, nl_, law_.pp, dt, earlier_from_[ut], r0, r1, out, touching_[ut]);
  std::vector<double>& history = nl_.history();
  const auto own_end = static_cast<std::int32_t>(r1);
  long contacts = pair_forces<N, D, T, Clamp, true>(p_, nl_, law_.pp, dt, r0, d, out, touching_[ut],
                                                 {history.data(), 0, own_end});
  if (d < r1) {  // only with a spring history (else d == r1)
    const std::int32_t k0 = nl_.row_start()[d], k1 = nl_.row_start()[r1];
    std::vector<double>& copy = deferred_xi_[ut];
    copy.assign(history.begin() + k0, history.begin() + k1);
    contacts += pair_forces<N, D, T, Clamp, true>(p_, nl_, law_.pp, dt, d, r1, out, touching_[ut], {copy.data(), k0, own_end});
  }
  clock_[ut].entries += nl_.row_start()[r1] - nl_.row_start()[r0];
  // Walls of this block's particles (candidates are in ascending order).
  const std::int32_t* cand = wall_candidates_.index().data();
  const std::size_t nc = wall_candidates_.index().size();
  WallLoadLog& log = thread_loads_[ut];
  log.clear();
  const std::size_t w0 = static_cast<std::size_t>(std::lower_bound(cand, cand + nc, static_cast<std::int32_t>(r0)) - cand);
  const std::size_t w1 = static_cast<std::size_t>(std::lower_bound(cand, cand + nc, static_cast<std::int32_t>(r1)) - cand);
  contacts += wall_forces<N, D, T, Clamp, Record>(p_, law_.pw, g_, wc_, dt, cand, w0, w1, log);
  thread_contacts_[ut] = contacts;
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

/// The serial part of a force pass: the container's geometry at t, the wall candidates, and (on
/// several threads) each thread's block of rows, made again after a rebuild or when the measured
/// balance calls for it.
void NativeBackend::prepare_forces() {
  g_.y_floor = motion_.y(t_);
  g_.v_wall = motion_.v(t_);
  g_.top = g_.y_floor + scene_.container.wall_height;
  if (wall_candidates_.stale(nl_, g_)) wall_candidates_.select(p_, nl_, g_, wc_);
  loads_.clear();
  if (threads_ == 1) return;
  const bool rebalance = rebalance_due();
  if (split_build_ == nl_.rebuilds() && !rebalance) return;
  split_build_ = nl_.rebuilds();
  split_rows();
}

/// Every kWindow steps, each thread's speed (list entries per second of its force pass): when the
/// slowest thread was more than kSlack behind the mean, the shares move halfway to the speeds'
/// (halfway: one window's timing is noisy). The cores of a VM change speed against each other by
/// up to 50 % within minutes; a fixed split leaves the faster thread waiting at every barrier.
bool NativeBackend::rebalance_due() {
  constexpr long kWindow = 64;
  constexpr double kSlack = 0.03;
  const ThreadSplit mode = scene_.native.thread_split;
  // By the step count: prepare_forces runs twice on a rebuild step.
  if (mode == ThreadSplit::Even || steps_ < window_end_) return false;
  window_end_ = steps_ + kWindow;
  if (mode == ThreadSplit::Scrambled) {  // shares 0.1-1.9 of even, a new cut each window
    double sum = 0;
    for (std::size_t t = 0; t < share_.size(); ++t)
      sum += share_[t] = 1 + 0.9 * std::sin(2.399963 * static_cast<double>(resplits_ * 7 + static_cast<long>(t)));
    for (double& s : share_) s /= sum;
    ++resplits_;
    return true;
  }
  double busiest = 0, mean = 0, speeds = 0;
  bool timed = true;  // false: an empty block, or no pass timed in the window
  for (const ThreadClock& c : clock_) {
    timed = timed && c.busy_s > 0 && c.entries > 0;
    speeds += timed ? c.entries / c.busy_s : 0;
    busiest = std::max(busiest, c.busy_s);
    mean += c.busy_s / static_cast<double>(clock_.size());
  }
  const bool resplit = timed && busiest > (1 + kSlack) * mean;
  for (std::size_t t = 0; t < share_.size(); ++t) {
    if (resplit) share_[t] = 0.5 * share_[t] + 0.5 * clock_[t].entries / clock_[t].busy_s / speeds;
    clock_[t] = ThreadClock{};
  }
  if (!resplit) return false;
  ++resplits_;
  return true;
}

/// The rows cut into blocks of share_[t] of the list entries, and what each block's thread must
/// know of the others' (mark_boundary).
void NativeBackend::split_rows() {
  const std::size_t n = p_.size();
  const auto& start = nl_.row_start();
  std::vector<std::size_t>& rows = row_split_;
  rows.assign(static_cast<std::size_t>(threads_) + 1, n);
  rows[0] = 0;
  double cumulative = 0;
  for (int t = 1; t < threads_; ++t) {
    cumulative += share_[static_cast<std::size_t>(t) - 1];
    const auto target = static_cast<std::int32_t>(static_cast<double>(start[n]) * cumulative);
    rows[t] = std::max(rows[t - 1], static_cast<std::size_t>(std::lower_bound(start.begin(), start.end() - 1, target) - start.begin()));
  }
  mark_boundary();
}

/// After a threaded force pass: the deferred springs put in the list, then the threads' contact
/// counts and wall loads summed in thread order (the wall loads contact by contact: the same
/// additions as one thread's).
void NativeBackend::gather_thread_results() {
  contacts_ = 0;
  std::vector<double>& history = nl_.history();
  for (int t = 0; t < threads_; ++t) {
    const auto ut = static_cast<std::size_t>(t);
    if (deferred_from_[ut] < row_split_[ut + 1]) {
      const std::vector<double>& copy = deferred_xi_[ut];
      std::copy(copy.begin(), copy.end(), history.begin() + nl_.row_start()[deferred_from_[ut]]);
    }
    contacts_ += thread_contacts_[ut];
    if (record_) thread_loads_[ut].add_to(loads_);
  }
}

void NativeBackend::compute_forces() {
  prepare_forces();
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

/// Every sort_interval rebuilds, re-sorts the arrays by space before the rebuild (the list is
/// renamed, then rebuilt), only from finite positions: a blown-up state is the build's to report.
void NativeBackend::sort_if_due() {
  if (scene_.native.sort_interval > 0 && nl_.rebuilds() % scene_.native.sort_interval == 0 &&
      std::all_of(p_.x.begin(), p_.x.end(), [](double v) { return std::isfinite(v); }) &&
      std::all_of(p_.y.begin(), p_.y.end(), [](double v) { return std::isfinite(v); }))
    sort_spatially();
}

/// Between two guard checks the state blew up to non-finite positions: stop now, before a force
/// pass runs on a list that no longer describes the particles.
void NativeBackend::fail_at_rebuild() {
  NumericalFailure f;
  f.kind = "nan", f.step = steps_, f.value = NAN;
  f.message = "non-finite position at a neighbour-list rebuild (the state blew up between guard checks; time step too large?)";
  failure_ = f;
}

/// Kick (half step) and drift of particles [i0, i1), with the neighbour-list rebuild test in the
/// same sweep; with `pending`, the last step's deferred second half kick first; the forces are then
/// set to the next force pass's starting value (see kick_drift). Elementwise, so which thread
/// sweeps which particles cannot change a bit. True when one moved past skin/2.
bool NativeBackend::first_half(std::size_t i0, std::size_t i1, bool pending) {
  const double dt = plan_.dt, h = 0.5 * dt;
  double* __restrict x = p_.x.data();
  double* __restrict y = p_.y.data();
  double* __restrict vx = p_.vx.data();
  double* __restrict vy = p_.vy.data();
  double* __restrict w = p_.w.data();
  double* __restrict fx = p_.fx.data();
  double* __restrict fy = p_.fy.data();
  double* __restrict tq = p_.tq.data();
  const double* __restrict im = p_.inv_m.data();
  const double* __restrict m = p_.m.data();
  const double* __restrict iI = p_.inv_I.data();
  const double* xr = nl_.x_ref();
  const double* yr = nl_.y_ref();
  const double lim2 = nl_.rebuild_threshold2(), g = scene_.gravity;
  bool moved;
  if (pending) {
    moved = kick_drift<true>(i0, i1, h, dt, x, y, vx, vy, fx, fy, im, m, g, xr, yr, lim2);
    if (rotation_) kick_rotation<true, true>(i0, i1, h, w, tq, iI);
  } else {
    moved = kick_drift<false>(i0, i1, h, dt, x, y, vx, vy, fx, fy, im, m, g, xr, yr, lim2);
    if (rotation_) kick_rotation<false, true>(i0, i1, h, w, tq, iI);
  }
  return moved;
}

/// The next step's first half on this thread's rows, right after its force pass (the data still
/// in its core's cache, and no barrier between the two): all but the block's boundary particles,
/// whose positions and velocities other threads may still be reading.
bool NativeBackend::first_half_fused(int thread) {
  const auto ut = static_cast<std::size_t>(thread);
  std::size_t from = row_split_[ut];
  bool moved = false;
  for (const std::int32_t b : boundary_[ut]) {  // mostly consecutive: skip the empty gaps
    if (static_cast<std::size_t>(b) > from) moved |= first_half(from, static_cast<std::size_t>(b), true);
    from = static_cast<std::size_t>(b) + 1;
  }
  return first_half(from, row_split_[ut + 1], true) | moved;
}

/// After the force pass's barrier: the boundary particles' first half (a column
/// or two of the bed per block, mostly consecutive: swept as runs).
bool NativeBackend::first_half_boundary() {
  bool moved = false;
  for (const auto& block : boundary_)
    for (std::size_t a = 0, e; a < block.size(); a = e) {
      for (e = a + 1; e < block.size() && block[e] == block[e - 1] + 1;) ++e;
      moved |= first_half(static_cast<std::size_t>(block[a]), static_cast<std::size_t>(block[e - 1]) + 1, true);
    }
  return moved;
}

/// For the row split just made: the particles each block's thread shares with another (see
/// boundary_), the first earlier row whose pairs reach into each block (earlier_from_), and the
/// first row of each block that a later block reads (deferred_from_). A row's partners are sorted,
/// so only its tail past the block's end is read.
void NativeBackend::mark_boundary() {
  const std::size_t n = p_.size(), nt = static_cast<std::size_t>(threads_);
  const auto& start = nl_.row_start();
  const auto& partner = nl_.partner();
  std::vector<std::uint8_t>& mark = boundary_mark_;
  mark.assign(n, 0);
  earlier_from_.assign(row_split_.begin(), row_split_.end() - 1);
  deferred_from_.assign(row_split_.begin() + 1, row_split_.end());
  for (std::size_t u = 0; u + 1 < nt; ++u) {
    const auto end = static_cast<std::int32_t>(row_split_[u + 1]);
    for (std::size_t i = row_split_[u]; i < static_cast<std::size_t>(end); ++i) {
      const std::int32_t last = start[i + 1] - 1;
      if (last < start[i] || partner[static_cast<std::size_t>(last)] < end) continue;
      mark[i] = 1;  // read by the partners' threads
      for (std::int32_t k = last; k >= start[i] && partner[static_cast<std::size_t>(k)] >= end; --k)
        mark[static_cast<std::size_t>(partner[static_cast<std::size_t>(k)])] = 1;
      // The later blocks this row reaches into: it is among their earlier rows.
      for (std::size_t v = u + 1; v < nt && row_split_[v] <= static_cast<std::size_t>(partner[static_cast<std::size_t>(last)]); ++v)
        earlier_from_[v] = std::min(earlier_from_[v], i);
    }
  }
  // A block's rows from the first that a later block reads (the earlier_from_ are ascending).
  if (!nl_.history().empty())
    for (std::size_t u = 0; u + 1 < nt; ++u)
      deferred_from_[u] = std::clamp(earlier_from_[u + 1], row_split_[u], row_split_[u + 1]);
  boundary_.resize(nt);
  for (std::size_t u = 0; u < nt; ++u) {
    auto& b = boundary_[u];
    b.clear();
    for (std::size_t i = row_split_[u]; i < row_split_[u + 1]; ++i)
      if (mark[i]) b.push_back(static_cast<std::int32_t>(i));
  }
}

/// The second half kick with the new forces is deferred to the next step's first pass over the
/// particles (one sweep of the velocities a step instead of two). Whatever reads velocities
/// between steps gets them as if kicked: read_state adds the kick on the fly, and a guard step
/// kicks now.
void NativeBackend::end_step() {
  kick_pending_ = true;
  if (steps_ % scene_.native.guard_interval == 0) {
    apply_pending_kick();
    if (auto f = check_guards(p_, nl_, g_, limits_, steps_, id_)) failure_ = f;
  }
}

void NativeBackend::step() {
  if (threads_ > 1) return advance_threads(1, {});
  if (failure_) return;
  const bool moved = first_half(0, p_.size(), kick_pending_);  // no OpenMP runtime call on one thread
  kick_pending_ = false;
  t_ = static_cast<double>(++steps_) * plan_.dt;  // from the step count: no accumulated round-off
  if (moved) {
    sort_if_due();
    if (!nl_.build(p_.x, p_.y, p_.r)) return fail_at_rebuild();
  }
  compute_forces();
  end_step();
}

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
        moved_flags(steps_)[ut] = first_half(row_split_[ut], row_split_[ut + 1], kick_pending_);
#pragma omp barrier
      }
      // The same on every thread, so all of them meet the single or none does.
      const std::uint8_t* moved = moved_flags(steps_);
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
      if (fuse) moved_flags(steps_ + 1)[ut] = first_half_fused(t);
      clock_[ut].busy_s += omp_get_wtime() - busy_from;
      const bool guard_step = steps_ % guard == 0;  // never fused
#pragma omp barrier
      if (guard_step) {  // each thread kicks and screens its rows (end_step on one thread)
        second_half_kick(row_split_[ut], row_split_[ut + 1]);
        thread_screens_[ut] = screen_guards(p_, nl_, g_, limits_, row_split_[ut], row_split_[ut + 1]);
#pragma omp barrier
      }
#pragma omp single
      {
        gather_thread_results();
        if (fuse) {
          moved_flags(steps_ + 1)[0] |= static_cast<std::uint8_t>(first_half_boundary());
          kick_pending_ = false;  // it went into the next step's first half
        } else if (guard_step) {
          kick_pending_ = false;
          GuardScreen screen;
          for (const GuardScreen& part : thread_screens_) screen.merge(part);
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

void NativeBackend::apply_pending_kick() {
  if (!kick_pending_) return;
  kick_pending_ = false;
  second_half_kick(0, p_.size());
}

/// The second half kick of particles [i0, i1) with the current forces (elementwise: the threads'
/// split cannot change a bit).
void NativeBackend::second_half_kick(std::size_t i0, std::size_t i1) {
  const double h = 0.5 * plan_.dt;
  double* vx = p_.vx.data();
  double* vy = p_.vy.data();
  double* w = p_.w.data();
  const double* fx = p_.fx.data();
  const double* fy = p_.fy.data();
  double* tq = p_.tq.data();  // not written (kick_rotation<false, false>)
  const double* im = p_.inv_m.data();
  const double* iI = p_.inv_I.data();
  kick(i0, i1, h, vx, vy, fx, fy, im);
  if (rotation_) kick_rotation<false, false>(i0, i1, h, w, tq, iI);
}

void NativeBackend::sort_spatially() {
  const std::vector<std::int32_t> order = spatial_order(p_.x, p_.y, nl_.skin() + 2 * r_max_);
  const std::vector<std::int32_t> where = inverse_order(order);
  std::vector<double> scratch;
  for (auto* v : p_.all()) apply_order(*v, order, scratch);
  for (auto& v : wc_.xi) apply_order(v, order, scratch);
  std::vector<std::uint8_t> scratch8;
  apply_order(wc_.touching, order, scratch8);
  std::vector<std::int32_t> scratch32;
  apply_order(id_, order, scratch32);
  nl_.renumber(where);
  wall_candidates_.renumber(where);
  ++sorts_;
}

void NativeBackend::read_state(ParticleState& out) const {
  if (ahead_) throw std::logic_error("native backend: read_state() called from advance()'s after_step (the particles are already in the next step)");
  // In spawn order, whatever the slots' order.
  const std::size_t n = p_.size();
  const double h = 0.5 * plan_.dt;
  for (auto* v : {&out.x, &out.y, &out.vx, &out.vy, &out.omega, &out.m, &out.d}) v->resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(id_[k]);
    out.x[i] = p_.x[k], out.y[i] = p_.y[k], out.vx[i] = p_.vx[k], out.vy[i] = p_.vy[k];
    out.omega[i] = p_.w[k], out.m[i] = p_.m[k], out.d[i] = 2 * p_.r[k];
    if (kick_pending_) {  // the deferred half kick, the same expression as kick()
      out.vx[i] += h * p_.fx[k] * p_.inv_m[k];
      out.vy[i] += h * p_.fy[k] * p_.inv_m[k];
      if (rotation_) out.omega[i] += h * p_.tq[k] * p_.inv_I[k];
    }
  }
}

nlohmann::json NativeBackend::active() const {
  const bool history = !nl_.history().empty() || !wc_.xi[0].empty();
  std::size_t bytes = nl_.bytes() + wall_candidates_.bytes() + p_.size() * (12 * sizeof(double) + 1 + sizeof(std::int32_t));
  for (const auto& v : wc_.xi) bytes += v.capacity() * sizeof(double);
  for (const auto& t : touching_) bytes += t.entry.capacity() * (3 * sizeof(std::int32_t) + 5 * sizeof(double));
  for (const auto& d : deferred_xi_) bytes += d.capacity() * sizeof(double);
  for (const auto& l : thread_loads_) bytes += l.fx.capacity() * (2 * sizeof(double) + 2);
  return {{"contact_model", law_.model.name},
          {"force_kernels", {{"normal", std::string(to_string(kernels_.normal))},
                             {"damping", std::string(to_string(kernels_.damping))},
                             {"tangential", std::string(to_string(kernels_.tangential))},
                             {"normal_force_clamped", law_.clamp}}},
          {"tangential_history", history},
          {"rotation", rotation_},
          {"wall_load_recording", record_},
          {"integrator", "velocity Verlet (kick-drift-kick), dashpot and slip at the half-step velocity"},
          {"spatial_sort", {{"every_rebuilds", scene_.native.sort_interval}, {"sorts", sorts_},
                            {"order", "grid cells column by column, bottom to top; observers see spawn order"}}},
          {"neighbour_search", {{"method", "cell grid + half Verlet list (CSR)"},
                                {"skin_m", nl_.skin()},
                                {"rebuild_rule", "max displacement > skin/2"},
                                {"rebuilds", nl_.rebuilds()},
                                {"listed_pairs_per_particle",
                                 p_.size() ? static_cast<double>(nl_.pair_count()) / static_cast<double>(p_.size()) : 0}}},
          {"dt_s", plan_.dt},
          {"steps_per_cycle", plan_.steps_per_cycle},
          {"threads", threads_},
          {"thread_split", {{"mode", to_string(scene_.native.thread_split)},
                            {"applies", threads_ > 1},
                            {"entry_shares", share_},
                            {"resplits", resplits_},
                            {"earlier_rows", [&] {  // per thread: rows of earlier blocks it computes again
                               std::vector<std::size_t> v;
                               for (std::size_t t = 0; t < earlier_from_.size(); ++t) v.push_back(row_split_[t] - earlier_from_[t]);
                               return v;
                             }()},
                            {"boundary_particles", [&] {
                               std::vector<std::size_t> v;
                               for (const auto& b : boundary_) v.push_back(b.size());
                               return v;
                             }()}}},
          {"memory_bytes_per_particle", p_.size() ? static_cast<double>(bytes) / static_cast<double>(p_.size()) : 0},
          {"runtime_guard", {{"interval_steps", scene_.native.guard_interval},
                             {"max_overlap_fraction", limits_.max_overlap_fraction},
                             {"ke_blowup_factor", limits_.ke_factor},
                             {"energy_scale_J", limits_.energy_scale}}}};
}

}  // namespace
}  // namespace native

std::unique_ptr<Backend> create_native_backend(const Scene& scene, int threads) {
  return std::make_unique<native::NativeBackend>(scene, threads);
}

nlohmann::json describe_native(const Scene& scene) {
  ResolvedContact law = resolve_contact(scene);
  TimeStepPlan plan = plan_time_step(scene, law);
  return {{"contact_law", law.to_json()},
          {"time_step", {{"dt_requested_s", plan.dt_requested},
                         {"dt_s", plan.dt},
                         {"steps_per_cycle", plan.steps_per_cycle},
                         {"dt_over_contact_time", plan.dt_over_tc},
                         {"dt_stable_s", law.dt_stable},
                         {"stiffest_mode", law.stiffest_mode},
                         {"stable", plan.dt <= law.dt_stable}}},
          {"skin_m", scene.native.skin_over_d * scene.particles.d_mean()}};
}

void check_native_time_step(const Scene& s) { check_native_time_step(s, resolve_contact(s)); }

void check_native_time_step(const Scene& s, const ResolvedContact& law) {
  TimeStepPlan plan = plan_time_step(s, law);
  if (plan.dt > law.dt_stable && !s.allow_unstable) {
    std::ostringstream m;
    m << "dt = " << plan.dt << " s exceeds the stable bound " << law.dt_stable << " s of the stiffest mode ("
      << law.stiffest_mode << "); allowed: dt <= " << law.dt_stable << " s; lower the time step or pass --allow-unstable";
    throw SpecError(s.time_step.dt ? "/time_step/dt" : "/time_step/fraction_of_contact_time", m.str());
  }
}

std::vector<std::string> native_ignored_fields(const Scene& scene) {
  // Box2D's own section, and the material parameters no sub-model of the scene's model reads.
  const ContactModel m = find_contact_model(scene.contact_model, "/contact_model");
  std::vector<std::string> out;
  for (const auto& leaf : scene.leaves) {
    bool box2d = leaf.rfind("/box2d", 0) == 0;
    auto ends = [&](const char* suffix) {
      std::string sfx(suffix);
      return leaf.rfind("/materials", 0) == 0 && leaf.size() > sfx.size() &&
             leaf.compare(leaf.size() - sfx.size(), sfx.size(), sfx) == 0;
    };
    bool unused_spring = ends("/k_t") && !m.reads_param(kTangentialStiffness);
    bool unused_mu = ends("/mu") && !m.reads_param(kFriction);
    if (box2d || unused_spring || unused_mu) out.push_back(leaf);
  }
  return out;
}

std::vector<std::string> native_used_fields(const Scene& scene) {
  auto ignored = native_ignored_fields(scene);
  std::vector<std::string> out;
  for (const auto& leaf : scene.leaves)
    if (std::find(ignored.begin(), ignored.end(), leaf) == ignored.end()) out.push_back(leaf);
  return out;
}

}  // namespace shaker
