#include "observe/wall_contacts.h"

#include <algorithm>
#include <cmath>

#include "observe/csv_text.h"

namespace shaker {

void WallContacts::begin(const RunContext& ctx) {
  const int bins = bins_;
  *this = WallContacts(bins);
  ctx_ = ctx;
  spc_ = ctx.steps_per_cycle;
  cycles_ = ctx.measure_cycles;
  applicable_ = spc_ > 0 && cycles_ > 0 && bins_ > 0;
  if (!applicable_) return;
  motion_.begin(ctx);
  bin_steps_ = steps_per_phase_bin(spc_, bins_);
  contacts_.assign(static_cast<std::size_t>(cycles_) * bins_, 0.0);
  onsets_.assign(static_cast<std::size_t>(cycles_) * bins_, 0.0);
  contacts_lr_.assign(static_cast<std::size_t>(bins_) * 2, 0.0);
  class_onsets_.assign(cycles_ * kMotions, 0.0);
  class_steps_.assign(cycles_ * kMotions, 0.0);
  class_contacts_.assign(cycles_ * kMotions, 0.0);
  onsets_lr_.assign(cycles_ * 2, 0.0);
  steps_seen_.assign(cycles_, 0);
}

void WallContacts::on_step(const StepSample& s) {
  if (!applicable_ || !s.loads || s.cycle < 0 || s.cycle >= cycles_) return;
  motion_.on_step(s);
  const WallLoads& l = *s.loads;
  const long c = s.cycle;
  const int b = phase_bin_of_step(s.step_in_cycle, spc_, bins_);
  const std::size_t k = static_cast<std::size_t>(c) * bins_ + b;
  const int nl = l[Wall::Left].contacts, nr = l[Wall::Right].contacts;
  const int onsets = l[Wall::Left].onsets + l[Wall::Right].onsets;
  contacts_[k] += nl + nr;
  onsets_[k] += onsets;
  contacts_lr_[2 * b] += nl, contacts_lr_[2 * b + 1] += nr;
  onsets_lr_[2 * c] += l[Wall::Left].onsets, onsets_lr_[2 * c + 1] += l[Wall::Right].onsets;
  const BedWindow w = motion_.window();
  const Motion m = w == BedWindow::Rest ? Resting : w == BedWindow::Impact ? Impact : motion_.u() > 0 ? Rising : Falling;
  class_onsets_[c * kMotions + m] += onsets;
  class_steps_[c * kMotions + m] += 1;
  class_contacts_[c * kMotions + m] += nl + nr;
  ++steps_seen_[c];
}

nlohmann::json WallContacts::finish() {
  nlohmann::json j;
  j["applicable"] = applicable_;
  if (!applicable_) {
    j["reason"] = "no vibration cycles (static scene)";
    return j;
  }
  std::vector<long> done;
  for (long c = 0; c < cycles_; ++c)
    if (steps_seen_[c] == spc_) done.push_back(c);
  auto series = [&](auto f) {
    std::vector<double> v;
    for (long c : done) v.push_back(f(c));
    return v;
  };
  std::vector<double> mean_contacts(bins_), per_cycle(bins_);
  nlohmann::json per_cycle_ci = nlohmann::json::array();
  for (int b = 0; b < bins_; ++b) {
    const double n = static_cast<double>(std::max(1L, bin_steps_[b]));
    mean_contacts[b] = block_mean(series([&](long c) { return contacts_[c * bins_ + b] / n; })).value;
    const Estimate e = block_mean(series([&](long c) { return onsets_[c * bins_ + b]; }));
    per_cycle[b] = e.value;
    per_cycle_ci.push_back(interval_json(e));
  }
  const double dt = ctx_.dt;
  const char* names[kMotions] = {"rising", "falling", "resting", "impact"};
  j["definition"] = "docs/observables.md#wall_contacts (v2)";
  j["cycles"] = static_cast<long>(done.size());
  j["phase_deg"] = phase_bin_centres_deg(bins_);
  j["contacts_mean"] = num_array(mean_contacts);
  j["per_cycle"] = num_array(per_cycle);
  j["per_cycle_ci95"] = per_cycle_ci;
  const Estimate total = block_mean(series([&](long c) {
    double sum = 0;
    for (int m = 0; m < kMotions; ++m) sum += class_onsets_[c * kMotions + m];
    return sum;
  }));
  const auto contact_total = series([&](long c) {
    double sum = 0;
    for (int m = 0; m < kMotions; ++m) sum += class_contacts_[c * kMotions + m];
    return sum;
  });
  j["onsets_total_per_cycle"] = num(total.value);
  j["ci95"]["onsets_total_per_cycle"] = interval_json(total);
  for (int m = 0; m < kMotions; ++m) {
    const auto on = series([&](long c) { return class_onsets_[c * kMotions + m]; });
    const auto st = series([&](long c) { return class_steps_[c * kMotions + m]; });
    const Estimate per = block_mean(on);
    const Estimate deg = block_mean(series([&](long c) { return class_steps_[c * kMotions + m] * 360.0 / spc_; }));
    std::vector<double> secs(st.size());
    for (std::size_t i = 0; i < st.size(); ++i) secs[i] = st[i] * dt;
    const Estimate rate = block_ratio(on, secs);
    const std::string n = names[m];
    j["onsets_" + n + "_per_cycle"] = num(per.value);
    j[n + "_deg"] = num(deg.value);
    j["onsets_" + n + "_per_s"] = num(rate.value);
    j["ci95"]["onsets_" + n + "_per_cycle"] = interval_json(per);
    j["ci95"][n + "_deg"] = interval_json(deg);
    j["ci95"]["onsets_" + n + "_per_s"] = interval_json(rate);
    const Estimate share = block_ratio(series([&](long c) { return class_contacts_[c * kMotions + m]; }), contact_total);
    j[n + "_contact_time_fraction"] = num(share.value);
    j["ci95"][n + "_contact_time_fraction"] = interval_json(share);
  }
  // Rising against falling under four definitions. Per cycle: counts; per second: each cycle's
  // onsets over the time spent in the class. "impact apart" leaves the impact out; "impact as
  // falling" counts it with the fall. The verdict of each: "rising" or "falling" when the 95 %
  // interval of the difference excludes zero, else "undecided".
  auto compare = [&](bool rate, bool impact_falls) {
    const Estimate diff = block_mean(series([&](long c) {
      const double* on = &class_onsets_[c * kMotions];
      const double* st = &class_steps_[c * kMotions];
      const double r = on[Rising], f = on[Falling] + (impact_falls ? on[Impact] : 0.0);
      if (!rate) return r - f;
      const double tr = st[Rising] * dt, tf = (st[Falling] + (impact_falls ? st[Impact] : 0.0)) * dt;
      return tr > 0 && tf > 0 ? r / tr - f / tf : kNaN;
    }));
    nlohmann::json o;
    o["rising_minus_falling"] = num(diff.value);
    o["ci95"] = interval_json(diff);
    o["verdict"] = diff.above_zero() ? "rising" : diff.below_zero() ? "falling" : "undecided";
    return o;
  };
  nlohmann::json& rvf = j["rising_vs_falling"];
  rvf["per_cycle_impact_apart"] = compare(false, false);
  rvf["per_s_impact_apart"] = compare(true, false);
  rvf["per_cycle_impact_as_falling"] = compare(false, true);
  rvf["per_s_impact_as_falling"] = compare(true, true);
  std::string common;
  for (const auto& [k, v] : rvf.items()) {
    const std::string verdict = v["verdict"].get<std::string>();
    if (common.empty()) common = verdict;
    else if (common != verdict) common = "depends_on_definition";
  }
  rvf["under_every_definition"] = common;
  const Estimate left = block_mean(series([&](long c) { return onsets_lr_[2 * c]; }));
  const Estimate right = block_mean(series([&](long c) { return onsets_lr_[2 * c + 1]; }));
  j["onsets_left_per_cycle"] = num(left.value);
  j["onsets_right_per_cycle"] = num(right.value);
  j["ci95"]["onsets_left_per_cycle"] = interval_json(left);
  j["ci95"]["onsets_right_per_cycle"] = interval_json(right);
  j["bed_motion"] = {{"landings", motion_.landings()},
                     {"momentum_anchors", motion_.anchors()},
                     {"max_anchor_residual_over_MgT", motion_.max_anchor_residual()}};
  j["file"] = "wall_contacts.csv";

  CsvText csv({"phase_deg", "contacts_mean", "contacts_left_mean", "contacts_right_mean", "onsets_per_cycle"});
  const std::vector<double> centres = phase_bin_centres_deg(bins_);
  const double nd = static_cast<double>(std::max<std::size_t>(1, done.size()));
  for (int b = 0; b < bins_; ++b) {
    const double n = static_cast<double>(std::max(1L, bin_steps_[b])) * nd;
    csv.row({centres[b], mean_contacts[b], contacts_lr_[2 * b] / n, contacts_lr_[2 * b + 1] / n, per_cycle[b]});
  }
  csv_ = csv.str();
  return j;
}

std::vector<std::pair<std::string, std::string>> WallContacts::files() const {
  if (csv_.empty()) return {};
  return {{"wall_contacts.csv", csv_}};
}

}  // namespace shaker
