#include "observe/block_stats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace shaker {

BlockPlan::BlockPlan(long cycles) : n_(std::max(0L, cycles)), b_(static_cast<int>(std::min<long>(kTargetBlocks, n_))) {}

int BlockPlan::block_of(long c) const {
  if (c < 0 || c >= n_ || b_ == 0) return -1;
  int b = static_cast<int>(c * b_ / n_);
  while (b + 1 < b_ && end(b) <= c) ++b;
  while (b > 0 && begin(b) > c) --b;
  return b;
}

double student_t975(int dof) {
  // Exact table for small dof; beyond, the Cornish-Fisher series (Abramowitz & Stegun 26.7.5),
  // which agrees with the table to 1e-4 at dof = 30.
  static constexpr std::array<double, 30> table = {
      12.7062, 4.30265, 3.18245, 2.77645, 2.57058, 2.44691, 2.36462, 2.30600, 2.26216, 2.22814,
      2.20099, 2.17881, 2.16037, 2.14479, 2.13145, 2.11991, 2.10982, 2.10092, 2.09302, 2.08596,
      2.07961, 2.07387, 2.06866, 2.06390, 2.05954, 2.05553, 2.05183, 2.04841, 2.04523, 2.04227};
  if (dof < 1) return kNaN;
  if (dof <= 30) return table[static_cast<std::size_t>(dof - 1)];
  const double z = 1.959963984540054, v = dof;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z, z9 = z7 * z * z;
  const double g1 = (z3 + z) / 4;
  const double g2 = (5 * z5 + 16 * z3 + 3 * z) / 96;
  const double g3 = (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / 384;
  const double g4 = (79 * z9 + 776 * z7 + 1482 * z5 - 1920 * z3 - 945 * z) / 92160;
  return z + g1 / v + g2 / (v * v) + g3 / (v * v * v) + g4 / (v * v * v * v);
}

Estimate ratio_of_block_sums(std::span<const double> num, std::span<const double> den) {
  Estimate e;
  double sn = 0, sd = 0;
  int used = 0;
  for (std::size_t b = 0; b < num.size() && b < den.size(); ++b) {
    if (!std::isfinite(num[b]) || !std::isfinite(den[b]) || (num[b] == 0 && den[b] == 0)) continue;
    sn += num[b], sd += den[b], ++used;
  }
  e.blocks = used;
  if (used == 0 || sd == 0) return e;
  e.value = sn / sd;
  if (used < 2) return e;
  double ss = 0;
  for (std::size_t b = 0; b < num.size() && b < den.size(); ++b) {
    if (!std::isfinite(num[b]) || !std::isfinite(den[b]) || (num[b] == 0 && den[b] == 0)) continue;
    const double r = num[b] - e.value * den[b];
    ss += r * r;
  }
  e.se = std::sqrt(ss * used / (used - 1.0)) / std::abs(sd);
  const double t = student_t975(used - 1);
  e.lo = e.value - t * e.se;
  e.hi = e.value + t * e.se;
  return e;
}

Estimate block_ratio(std::span<const double> num, std::span<const double> den) {
  std::vector<double> n, d;
  for (std::size_t c = 0; c < num.size() && c < den.size(); ++c) {
    if (std::isfinite(num[c]) && std::isfinite(den[c])) n.push_back(num[c]), d.push_back(den[c]);
  }
  BlockPlan plan(static_cast<long>(n.size()));
  std::vector<double> bn(plan.blocks(), 0.0), bd(plan.blocks(), 0.0);
  for (long c = 0; c < plan.cycles(); ++c) {
    const int b = plan.block_of(c);
    bn[b] += n[c], bd[b] += d[c];
  }
  Estimate e = ratio_of_block_sums(bn, bd);
  e.samples = plan.cycles();
  return e;
}

Estimate block_mean(std::span<const double> per_cycle) {
  std::vector<double> ones(per_cycle.size());
  for (std::size_t c = 0; c < per_cycle.size(); ++c) ones[c] = std::isfinite(per_cycle[c]) ? 1.0 : kNaN;
  return block_ratio(per_cycle, ones);
}

Estimate jackknife(double full, std::span<const double> loo) {
  Estimate e;
  e.value = full;
  std::vector<double> v;
  for (double x : loo)
    if (std::isfinite(x)) v.push_back(x);
  e.blocks = static_cast<int>(v.size());
  e.samples = e.blocks;
  if (v.size() < 2 || !std::isfinite(full)) return e;
  double mean = 0;
  for (double x : v) mean += x;
  mean /= v.size();
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double b = v.size();
  e.se = std::sqrt((b - 1) / b * ss);
  const double t = student_t975(static_cast<int>(v.size()) - 1);
  e.lo = full - t * e.se;
  e.hi = full + t * e.se;
  return e;
}

Estimate block_circular_mean_deg(std::span<const double> deg) {
  double sx = 0, sy = 0;
  for (double a : deg) {
    if (!std::isfinite(a)) continue;
    sx += std::cos(a * std::numbers::pi / 180), sy += std::sin(a * std::numbers::pi / 180);
  }
  if (sx == 0 && sy == 0) return {};
  const double centre = std::atan2(sy, sx) * 180 / std::numbers::pi;
  std::vector<double> unwrapped(deg.size());
  for (std::size_t c = 0; c < deg.size(); ++c) {
    if (!std::isfinite(deg[c])) {
      unwrapped[c] = kNaN;
      continue;
    }
    double d = std::fmod(deg[c] - centre, 360.0);
    if (d > 180) d -= 360;
    if (d <= -180) d += 360;
    unwrapped[c] = centre + d;
  }
  Estimate e = block_mean(unwrapped);
  const double shift = std::floor(e.value / 360.0) * 360.0;
  e.value -= shift, e.lo -= shift, e.hi -= shift;
  return e;
}

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json num_array(std::span<const double> v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(num(x));
  return a;
}

nlohmann::json interval_json(const Estimate& e) {
  if (!e.has_interval()) return nullptr;
  return nlohmann::json::array({e.lo, e.hi});
}

}  // namespace shaker
