#include "native_backend/thread_schedule.h"

#include <algorithm>
#include <cmath>

namespace shaker::native {

ThreadSchedule::ThreadSchedule(int n) : threads(n) {
  if (n <= 1) return;
  const auto nt = static_cast<std::size_t>(n);
  loads.resize(nt);
  screens.resize(nt);
  deferred_xi.resize(nt);
  share.assign(nt, 1.0 / n);
  clock.resize(nt);
  contacts.assign(nt, 0);
  moved.assign(2 * nt, 0);
}

void ThreadSchedule::update(const NeighbourList& nl, std::size_t particles, ThreadSplit mode, long step) {
  const bool rebalance = rebalance_due(mode, step);
  if (split_build == nl.rebuilds() && !rebalance) return;
  split_build = nl.rebuilds();
  split_rows(nl, particles);
}

/// Every kWindow steps, each thread's speed (list entries per second of its force pass): when the
/// slowest thread was more than kSlack behind the mean, the shares move halfway to the speeds'
/// (halfway: one window's timing is noisy). The cores of a VM change speed against each other by
/// up to 50 % within minutes; a fixed split leaves the faster thread waiting at every barrier.
bool ThreadSchedule::rebalance_due(ThreadSplit mode, long step) {
  constexpr long kWindow = 64;
  constexpr double kSlack = 0.03;
  // By the step count: the force pass's preparation runs twice on a rebuild step.
  if (mode == ThreadSplit::Even || step < window_end) return false;
  window_end = step + kWindow;
  if (mode == ThreadSplit::Scrambled) {  // shares 0.1-1.9 of even, a new cut each window
    double sum = 0;
    for (std::size_t t = 0; t < share.size(); ++t)
      sum += share[t] = 1 + 0.9 * std::sin(2.399963 * static_cast<double>(resplits * 7 + static_cast<long>(t)));
    for (double& s : share) s /= sum;
    ++resplits;
    return true;
  }
  double busiest = 0, mean = 0, speeds = 0;
  bool timed = true;  // false: an empty block, or no pass timed in the window
  for (const Clock& c : clock) {
    timed = timed && c.busy_s > 0 && c.entries > 0;
    speeds += timed ? c.entries / c.busy_s : 0;
    busiest = std::max(busiest, c.busy_s);
    mean += c.busy_s / static_cast<double>(clock.size());
  }
  const bool resplit = timed && busiest > (1 + kSlack) * mean;
  for (std::size_t t = 0; t < share.size(); ++t) {
    if (resplit) share[t] = 0.5 * share[t] + 0.5 * clock[t].entries / clock[t].busy_s / speeds;
    clock[t] = Clock{};
  }
  if (!resplit) return false;
  ++resplits;
  return true;
}

/// The rows cut into blocks of share[t] of the list entries, and what each block's thread must
/// know of the others' (mark_boundary).
void ThreadSchedule::split_rows(const NeighbourList& nl, std::size_t n) {
  const auto& start = nl.row_start();
  std::vector<std::size_t>& rows = row_split;
  rows.assign(static_cast<std::size_t>(threads) + 1, n);
  rows[0] = 0;
  double cumulative = 0;
  for (int t = 1; t < threads; ++t) {
    cumulative += share[static_cast<std::size_t>(t) - 1];
    const auto target = static_cast<std::int32_t>(static_cast<double>(start[n]) * cumulative);
    rows[t] = std::max(rows[t - 1], static_cast<std::size_t>(std::lower_bound(start.begin(), start.end() - 1, target) - start.begin()));
  }
  mark_boundary(nl, n);
}

/// For the row split just made: the particles each block's thread shares with another (see
/// boundary), the first earlier row whose pairs reach into each block (earlier_from), and the
/// first row of each block that a later block reads (deferred_from). A row's partners are sorted,
/// so only its tail past the block's end is read.
void ThreadSchedule::mark_boundary(const NeighbourList& nl, std::size_t n) {
  const auto nt = static_cast<std::size_t>(threads);
  const auto& start = nl.row_start();
  const auto& partner = nl.partner();
  std::vector<std::uint8_t>& mark = boundary_mark_;
  mark.assign(n, 0);
  earlier_from.assign(row_split.begin(), row_split.end() - 1);
  deferred_from.assign(row_split.begin() + 1, row_split.end());
  for (std::size_t u = 0; u + 1 < nt; ++u) {
    const auto end = static_cast<std::int32_t>(row_split[u + 1]);
    for (std::size_t i = row_split[u]; i < static_cast<std::size_t>(end); ++i) {
      const std::int32_t last = start[i + 1] - 1;
      if (last < start[i] || partner[static_cast<std::size_t>(last)] < end) continue;
      mark[i] = 1;  // read by the partners' threads
      for (std::int32_t k = last; k >= start[i] && partner[static_cast<std::size_t>(k)] >= end; --k)
        mark[static_cast<std::size_t>(partner[static_cast<std::size_t>(k)])] = 1;
      // The later blocks this row reaches into: it is among their earlier rows.
      for (std::size_t v = u + 1; v < nt && row_split[v] <= static_cast<std::size_t>(partner[static_cast<std::size_t>(last)]); ++v)
        earlier_from[v] = std::min(earlier_from[v], i);
    }
  }
  // A block's rows from the first that a later block reads (the earlier_from are ascending).
  if (!nl.history().empty())
    for (std::size_t u = 0; u + 1 < nt; ++u)
      deferred_from[u] = std::clamp(earlier_from[u + 1], row_split[u], row_split[u + 1]);
  boundary.resize(nt);
  for (std::size_t u = 0; u < nt; ++u) {
    auto& b = boundary[u];
    b.clear();
    for (std::size_t i = row_split[u]; i < row_split[u + 1]; ++i)
      if (mark[i]) b.push_back(static_cast<std::int32_t>(i));
  }
}

/// After a threaded force pass: the deferred springs put in the list, then the threads' contact
/// counts and wall loads summed in thread order (the wall loads contact by contact: the same
/// additions as one thread's).
long ThreadSchedule::gather(NeighbourList& nl, WallLoads* loads_out) {
  long total = 0;
  std::vector<double>& history = nl.history();
  for (int t = 0; t < threads; ++t) {
    const auto ut = static_cast<std::size_t>(t);
    if (deferred_from[ut] < row_split[ut + 1]) {
      const std::vector<double>& copy = deferred_xi[ut];
      std::copy(copy.begin(), copy.end(), history.begin() + nl.row_start()[deferred_from[ut]]);
    }
    total += contacts[ut];
    if (loads_out) loads[ut].add_to(*loads_out);
  }
  return total;
}

std::size_t ThreadSchedule::bytes() const {
  std::size_t b = 0;
  for (const auto& d : deferred_xi) b += d.capacity() * sizeof(double);
  for (const auto& l : loads) b += l.fx.capacity() * (2 * sizeof(double) + 2);
  return b;
}

}  // namespace shaker::native
