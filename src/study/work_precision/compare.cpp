#include "study/work_precision/compare.h"

#include <algorithm>
#include <cmath>

#include "backends/backend_table.h"
#include "results/format.h"
#include "scene/reference_configuration.h"

namespace shaker::report {

namespace {

const WpRun& run_at(const WpSet& s, int i) { return s.runs[static_cast<std::size_t>(i)]; }

NoiseFloor unknown_noise() {
  NoiseFloor n;
  n.fill(kNaN);
  return n;
}

NoiseFloor replicate_noise(const WpSet& s, const WpBackend& b) {
  NoiseFloor n = unknown_noise();
  if (b.reference < 0 || b.replicate < 0) return n;
  const BedErrors e = bed_errors(run_at(s, b.replicate).rec->result, run_at(s, b.reference).rec->result);
  for (std::size_t k = 0; k < kBedObsCount; ++k) n[k] = e[k].value;
  return n;
}

/// Rows of a comparison: the backend's ladder then its knobs, less `skip` runs (the reference, and the
/// replicate whose error is the noise floor itself).
void fill_rows(WpComparison& c, const WpSet& s, const WpBackend& b, const WpRun* ref, std::vector<int> skip) {
  auto skipped = [&](int i) { return std::find(skip.begin(), skip.end(), i) != skip.end(); };
  for (const auto* list : {&b.ladder, &b.knobs})
    for (int i : *list) {
      if (skipped(i)) continue;
      c.rows.push_back(i);
      c.errors.push_back(bed_errors(run_at(s, i).rec->result, ref->rec->result));
      if (list == &b.ladder && b.is_ref_seed(s.runs, i)) c.ladder.push_back(i);
    }
}

}  // namespace

std::string setting_value(const WpRun& w) { return w.knob == "steps per cycle" ? w.value + " steps/cycle" : w.value; }

std::string setting_label(const WpRun& w) { return w.backend + " " + setting_value(w) + " (seed " + w.rec->seed + ")"; }

bool within_noise(double error, double noise) { return std::isfinite(error) && std::isfinite(noise) && error <= noise; }

std::string error_cell(double error, double noise, const BedObsInfo& o) {
  if (!std::isfinite(error)) return "n/a";
  if (within_noise(error, noise)) return "≤ noise (" + fmt(noise * o.shown_scale) + ")";
  return fmt(error * o.shown_scale);
}

std::vector<WpComparison> wp_comparisons(const WpSet& s) {
  std::vector<WpComparison> out(3);
  WpComparison& n = out[0];
  WpComparison& self = out[1];
  WpComparison& gap = out[2];
  // The names come from the table: the reference configuration's backend and the first rigid one.
  const BackendEntry& soft = find_backend(kReferenceBackend, "reference backend");
  const BackendEntry* rigid = &soft;
  for (const auto& e : backend_table())
    if (e.rigid) {
      rigid = &e;
      break;
    }
  const std::string sn = soft.display_name, rn = rigid->display_name;
  n.id = soft.name, n.label = sn + " vs " + sn + " finest", n.backend = soft.name;
  self.id = rigid->name + "_self", self.label = rn + " vs " + rn + " finest (self-convergence)", self.backend = rigid->name;
  gap.id = rigid->name + "_gap", gap.label = rn + " vs " + sn + " finest (model gap)", gap.backend = rigid->name;
  self.rigid = gap.rigid = true;
  gap.model_gap = true;

  const WpBackend& nb = s.reference;
  const WpBackend& bb = s.rigid;
  const NoiseFloor nn = replicate_noise(s, nb), bn = replicate_noise(s, bb);
  auto replicate_text = [&](const WpBackend& b, const std::string& name) {
    return b.replicate >= 0 ? "seed " + run_at(s, b.replicate).rec->seed + " − seed " + run_at(s, b.reference).rec->seed +
                                  " at the " + name + " finest setting"
                            : "unknown: no second seed at the " + name + " finest setting";
  };

  // A backend against its own finest setting (native: the dt ladder; Box2D: self-convergence).
  auto against_own_finest = [&](auto& c, const WpBackend& b, const NoiseFloor& noise, const std::string& name,
                                const std::string& ladder) {
    c.noise = noise;
    c.noise_source = replicate_text(b, name);
    if (b.reference < 0) {
      c.missing = b.ladder.empty() && b.knobs.empty() ? "no " + name + " runs"
                                                      : "no " + name + " reference (no run on the " + ladder + ")";
      return;
    }
    c.reference = b.reference;
    c.reference_label = setting_label(run_at(s, b.reference));
    fill_rows(c, s, b, &run_at(s, b.reference), {b.reference, b.replicate});
  };
  against_own_finest(n, nb, nn, sn, sn + " dt ladder");
  against_own_finest(self, bb, bn, rn, "steps-per-cycle ladder");

  // The gap's error holds the seed noise of both backends: noise² = (nf_native² + nf_box2d²)/2, the
  // expected squared difference of two independent runs (each replicate difference holds 2σ²).
  gap.noise = unknown_noise();
  for (std::size_t k = 0; k < kBedObsCount; ++k)
    if (std::isfinite(nn[k]) && std::isfinite(bn[k])) gap.noise[k] = std::sqrt(0.5 * (nn[k] * nn[k] + bn[k] * bn[k]));
  gap.noise_source = nb.replicate >= 0 && bb.replicate >= 0
                         ? "√((" + sn + "² + " + rn + "²)/2) of the two replicate noise floors"
                         : "unknown: needs both backends' replicates";
  if (bb.ladder.empty() && bb.knobs.empty()) gap.missing = "no " + rn + " runs";
  else if (nb.reference < 0)
    gap.missing = "no " + sn + " reference (the model gap is taken against the " + sn + " finest setting)";
  else {
    gap.reference = nb.reference;
    gap.reference_label = setting_label(run_at(s, nb.reference));
    fill_rows(gap, s, bb, &run_at(s, nb.reference), {});
  }
  return out;
}

std::string time_to_eps(const WpSet& s, const WpComparison& c, std::size_t obs, double eps) {
  const BedObsInfo& o = bed_observables()[obs];
  const double noise = c.noise[obs];
  if (!c.missing.empty()) return "n/a (" + c.missing + ")";
  if (std::isfinite(noise) && eps < noise)
    return "below noise floor resolution (noise " + fmt(noise * o.shown_scale) + ")";
  // Candidates: the ladder at the reference's seed, cheapest (fewest steps per cycle) first.
  std::vector<std::pair<int, double>> cand;  // (run, error)
  for (std::size_t r = 0; r < c.rows.size(); ++r)
    if (std::find(c.ladder.begin(), c.ladder.end(), c.rows[r]) != c.ladder.end() && c.errors[r][obs].defined())
      cand.emplace_back(c.rows[r], c.errors[r][obs].value);
  std::stable_sort(cand.begin(), cand.end(), [&](const auto& a, const auto& b) {
    return run_at(s, a.first).steps_per_cycle < run_at(s, b.first).steps_per_cycle;
  });
  if (cand.empty()) return "n/a (no ladder setting with a defined error)";
  for (std::size_t k = 0; k < cand.size(); ++k) {
    if (!(cand[k].second <= eps)) continue;
    const WpRun& w = run_at(s, cand[k].first);
    const double e = cand[k].second;
    std::string t = setting_value(w) + ": " + fmt(w.s_per_cycle) + " s/cycle (error " +
                    (within_noise(e, noise) ? "≤ noise, " + fmt(noise * o.shown_scale) : fmt(e * o.shown_scale)) + " " +
                    o.shown_unit + ")";
    // A finer setting above ε says the pick may be luck; stated, not corrected.
    for (std::size_t m = k + 1; m < cand.size(); ++m)
      if (cand[m].second > eps) {
        const WpRun& f = run_at(s, cand[m].first);
        t += "; finer " + setting_value(f) + " exceeds ε (" + fmt(cand[m].second * o.shown_scale) + " " + o.shown_unit + ")";
        break;
      }
    return t;
  }
  double best = cand.front().second;
  for (const auto& [i, e] : cand) best = std::min(best, e);
  return "not reached (smallest error " + fmt(best * o.shown_scale) + " " + o.shown_unit + ")";
}

}  // namespace shaker::report
