#pragma once
// The thread schedule of the native backend's force pass: each thread's block of rows of the half
// list, the measured rebalancing of the blocks, what a block shares with the others (its boundary
// particles, the earlier rows whose pairs reach into it, its rows whose springs a later block reads
// and so are written to a copy until the barrier), and each thread's results of a step, summed in
// thread order. The bits of a step do not depend on any of it (docs/native.md, "Threads").

#include <cstddef>
#include <cstdint>
#include <vector>

#include "backend/wall_loads.h"
#include "native_backend/neighbour_list.h"
#include "native_backend/runtime_guard.h"
#include "native_backend/walls.h"
#include "scene/scene.h"

namespace shaker::native {

struct ThreadSchedule {
  int threads = 1;
  /// Thread t's rows (and particles) are [row_split[t], row_split[t + 1]).
  std::vector<std::size_t> row_split;
  /// Per thread, the first of the earlier rows whose pairs reach into its block (row_split[t]
  /// when none): it adds their share to its particles itself (earlier_rows_forces).
  std::vector<std::size_t> earlier_from;
  /// Per thread, the first of its rows that a later thread reads for earlier_rows_forces: their
  /// new springs go to deferred_xi during the force pass (the later thread reads the old ones) and
  /// into the list after its barrier (put_deferred_springs).
  std::vector<std::size_t> deferred_from;
  std::vector<std::vector<double>> deferred_xi;
  /// Per thread, its block's particles that another thread reads in the force pass (partners of
  /// an earlier block's rows, rows with a partner in a later block), ascending: a fused first half
  /// leaves them out, and they are swept after the barrier.
  std::vector<std::vector<std::int32_t>> boundary;

  /// Per thread, its results of a force pass or a guard step: wall contacts logged in candidate
  /// order, the contact count, the guard screen of its rows.
  std::vector<WallLoadLog> loads;
  std::vector<long> contacts;
  std::vector<GuardScreen> screens;
  /// Per thread, whether its first half moved a particle past skin/2: two sets, by the parity of
  /// the step the first half belongs to. A thread fusing the next step's first half writes while
  /// a slower one may still read this step's flags (see NativeBackend::advance_threads).
  std::vector<std::uint8_t> moved;
  std::uint8_t* moved_flags(long step) { return moved.data() + (step & 1) * threads; }

  /// Measured balance: each thread's share of the list entries, and its busy time and entries over
  /// the current window. The split follows the threads' speed; the bits do not depend on it.
  struct alignas(64) Clock {
    double busy_s = 0, entries = 0;
  };
  std::vector<double> share;
  std::vector<Clock> clock;
  long window_end = 0;   ///< the step that ends the current balance window
  long resplits = 0;
  long split_build = -1; ///< NeighbourList::rebuilds() the row split was made for

  /// For `n` threads (> 1), even shares, no split yet.
  explicit ThreadSchedule(int n = 1);
  /// Whether the rows are to be split again at step `step` (rebalance_due), and if so, splits them.
  void update(const NeighbourList& nl, std::size_t particles, ThreadSplit mode, long step);
  /// After a force pass's barrier: the deferred springs into the list; returns the contacts summed
  /// and adds the wall loads to `loads_out` when recording (in thread order: candidate order).
  long gather(NeighbourList& nl, WallLoads* loads_out);
  /// Bytes of the per-thread copies and logs (for active()'s memory figure).
  std::size_t bytes() const;

 private:
  bool rebalance_due(ThreadSplit mode, long step);
  void split_rows(const NeighbourList& nl, std::size_t particles);
  void mark_boundary(const NeighbourList& nl, std::size_t particles);
  std::vector<std::uint8_t> boundary_mark_;  ///< mark_boundary's per-particle flags
};

}  // namespace shaker::native
