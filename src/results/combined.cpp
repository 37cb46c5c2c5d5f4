#include "results/combined.h"

#include <algorithm>
#include <cmath>

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>

#include "observe/block_stats.h"

namespace shaker::report {

double t975(int dof) { return student_t975(std::max(1, dof)); }

double t975_real(double dof) {
  if (!(dof > 0)) return kNaN;
  return boost::math::quantile(boost::math::students_t(dof), 0.975);
}

const char* pooling_name(Pooling p) {
  switch (p) {
    case Pooling::One: return "one seed";
    case Pooling::Pooled: return "pooled";
    case Pooling::RandomEffects: return "random effects";
    case Pooling::SpreadOnly: return "spread only";
  }
  return "?";
}

Combined combine_seeds(const std::vector<SeedSample>& samples) {
  Combined c;
  std::vector<const SeedSample*> used;
  for (const auto& s : samples)
    if (s.defined() && std::isfinite(s.value)) used.push_back(&s);
  if (used.empty()) return c;
  const int k = static_cast<int>(used.size());
  double cycles = 0;
  bool all_intervals = true;
  for (const auto* s : used) {
    cycles += s->cycles;
    all_intervals = all_intervals && s->lo == s->lo && s->hi == s->hi;
  }
  c.seeds = k;
  c.cycles = cycles;
  if (k == 1) {
    // One run: its own interval, exactly as recorded (it need not be symmetric about the value).
    c.value = used[0]->value, c.lo = used[0]->lo, c.hi = used[0]->hi;
    return c;
  }
  auto spread_interval = [&](double centre) {
    double mean = 0, var = 0;
    for (const auto* s : used) mean += s->value / k;
    for (const auto* s : used) var += (s->value - mean) * (s->value - mean) / (k - 1);
    const double half = t975(k - 1) * std::sqrt(var / k);
    c.lo = centre - half, c.hi = centre + half;
  };
  if (!all_intervals) {
    double mean = 0;
    for (const auto* s : used) mean += s->value / k;
    c.value = mean, c.pooling = Pooling::SpreadOnly;
    spread_interval(mean);
    return c;
  }
  // Per-seed standard errors and their degrees of freedom (the seed's blocks less one).
  std::vector<double> x(k), se2(k), nu(k), w(k);
  double wsum = 0;
  for (int i = 0; i < k; ++i) {
    const SeedSample& s = *used[static_cast<std::size_t>(i)];
    nu[i] = std::max(1.0, std::min<double>(kTargetBlocks, std::max(2.0, s.cycles)) - 1);
    const double se = 0.5 * (s.hi - s.lo) / t975(static_cast<int>(nu[i]));
    x[i] = s.value, se2[i] = se * se;
    w[i] = s.cycles > 0 ? s.cycles : 1.0;
    wsum += w[i];
  }
  // Fixed effect: the seeds' cycles pooled.
  double fe = 0;
  for (int i = 0; i < k; ++i) fe += w[i] / wsum * x[i];
  // The test for a between-seed offset: a one-way analysis of variance of the seeds' blocks. Each
  // seed's per-cycle variance is cycles_i se_i^2; pooled over the seeds (weights nu_i) it is the
  // within-seed mean square, and sum n_i (x_i - fe)^2 / (k - 1) the between-seed one, whose ratio
  // is F(k - 1, sum nu_i) without an offset. A seed with a zero standard error (a constant
  // quantity) makes any difference from it an offset.
  double within = 0, nu_sum = 0, between = 0;
  for (int i = 0; i < k; ++i) {
    within += nu[i] * w[i] * se2[i], nu_sum += nu[i];
    between += w[i] * (x[i] - fe) * (x[i] - fe);
  }
  within /= nu_sum, between /= (k - 1);
  double p = 1;
  const bool zero_se = !(within > 0);
  if (!zero_se) {
    p = boost::math::cdf(boost::math::complement(boost::math::fisher_f(k - 1, nu_sum), between / within));
  } else {
    bool same = true;
    for (double v : x) same = same && v == x[0];
    p = same ? 1.0 : 0.0;
  }
  c.offset_p = p;
  if (k == 2 && p >= kSeedOffsetAlpha) {
    // One process: the within-seed variance per cycle pooled, over both seeds' cycles, with the
    // dof of all their blocks; scaled by sqrt(between / within) where the seeds scatter more than
    // their errors say (the Birge ratio).
    c.value = fe, c.pooling = Pooling::Pooled;
    const double half = within > 0 ? t975_real(nu_sum) * std::sqrt(within / wsum) * std::max(1.0, std::sqrt(between / within)) : 0.0;
    c.lo = fe - half, c.hi = fe + half;
    return c;
  }
  c.pooling = Pooling::RandomEffects;
  bool any_zero = false;
  for (double v : se2) any_zero = any_zero || !(v > 0);
  if (any_zero) {
    double mean = 0;
    for (double v : x) mean += v / k;
    c.value = mean;
    spread_interval(mean);
    return c;
  }
  // DerSimonian-Laird between-seed variance (Cochran's Q about the inverse-variance mean; zero
  // unless Q exceeds its expectation k - 1), the Hartung-Knapp variance of the weighted mean and
  // t with k - 1 dof: from three seeds on this covers at the nominal rate whatever the offset
  // (tests/results/seed_pooling_test.cpp), where a pre-test that pooled undetected offsets would not.
  // The seeds' squared errors from the pooled per-cycle variance (one scene, one process within a
  // seed): weights that are not themselves noisy estimates, which would make the interval too
  // narrow (a coverage of 0.92 with six seeds of their own errors, 0.94 with these).
  for (int i = 0; i < k; ++i) se2[i] = within / w[i];
  double iv = 0, ivsum = 0, iv2sum = 0, q = 0;
  for (int i = 0; i < k; ++i) iv += x[i] / se2[i], ivsum += 1 / se2[i], iv2sum += 1 / (se2[i] * se2[i]);
  iv /= ivsum;
  for (int i = 0; i < k; ++i) q += (x[i] - iv) * (x[i] - iv) / se2[i];
  const double tau2 = std::max(0.0, (q - (k - 1)) / (ivsum - iv2sum / ivsum));
  double re = 0, rsum = 0;
  for (int i = 0; i < k; ++i) re += x[i] / (se2[i] + tau2), rsum += 1 / (se2[i] + tau2);
  re /= rsum;
  double hk = 0;
  for (int i = 0; i < k; ++i) hk += (x[i] - re) * (x[i] - re) / (se2[i] + tau2);
  hk /= (k - 1) * rsum;
  const double half = t975(k - 1) * std::sqrt(hk);
  c.value = re, c.lo = re - half, c.hi = re + half;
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
