#include "results/combined.h"

#include <algorithm>
#include <cmath>

#include "observe/block_stats.h"

namespace shaker::report {

double t975(int dof) { return student_t975(std::max(1, dof)); }

Combined combine_seeds(const std::vector<SeedSample>& samples) {
  Combined c;
  std::vector<const SeedSample*> used;
  for (const auto& s : samples)
    if (s.defined() && std::isfinite(s.value)) used.push_back(&s);
  if (used.empty()) return c;
  const int k = static_cast<int>(used.size());
  double sum = 0, cycles = 0;
  bool all_intervals = true;
  double sum_h2 = 0;
  for (const auto* s : used) {
    sum += s->value;
    cycles += s->cycles;
    if (s->lo == s->lo && s->hi == s->hi) {
      double h = 0.5 * (s->hi - s->lo);
      sum_h2 += h * h;
    } else {
      all_intervals = false;
    }
  }
  c.seeds = k;
  c.cycles = cycles;
  c.value = sum / k;
  if (k == 1) {
    // One run: its own interval, exactly as recorded (it need not be symmetric about the value).
    c.lo = used[0]->lo;
    c.hi = used[0]->hi;
    return c;
  }
  double var = 0;
  for (const auto* s : used) var += (s->value - c.value) * (s->value - c.value);
  var /= (k - 1);
  const double between = t975(k - 1) * std::sqrt(var / k);
  const double within = all_intervals ? std::sqrt(sum_h2) / k : kNaN;
  const double half = all_intervals ? std::max(within, between) : between;
  c.lo = c.value - half;
  c.hi = c.value + half;
  return c;
}

Combined difference(const Combined& a, const Combined& b) {
  Combined d;
  d.value = a.value - b.value;
  d.seeds = std::min(a.seeds, b.seeds);
  d.cycles = std::min(a.cycles, b.cycles);
  if (a.has_interval() && b.has_interval()) {
    const double h = std::hypot(a.half(), b.half());
    d.lo = d.value - h;
    d.hi = d.value + h;
  }
  return d;
}

Combined mean_of(const std::vector<Combined>& parts) {
  Combined m;
  std::vector<const Combined*> used;
  for (const auto& p : parts)
    if (p.defined()) used.push_back(&p);
  if (used.empty()) return m;
  double sum = 0, h2 = 0;
  bool intervals = true;
  for (const auto* p : used) {
    sum += p->value;
    if (p->has_interval()) h2 += p->half() * p->half();
    else intervals = false;
    m.seeds = std::max(m.seeds, p->seeds);
    m.cycles = std::max(m.cycles, p->cycles);
  }
  const double n = static_cast<double>(used.size());
  m.value = sum / n;
  if (intervals) {
    const double h = std::sqrt(h2) / n;
    m.lo = m.value - h;
    m.hi = m.value + h;
  }
  return m;
}

}  // namespace shaker::report
