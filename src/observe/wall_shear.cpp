#include "observe/wall_shear.h"

#include <algorithm>
#include <cmath>

#include "observe/csv_text.h"

namespace shaker {

void WallShear::begin(const RunContext& ctx) {
  const int bins = bins_;
  *this = WallShear(bins);
  ctx_ = ctx;
  if (ctx.scene) left_frame_ = side_wall_frame(ctx.scene->container, Wall::Left), right_frame_ = side_wall_frame(ctx.scene->container, Wall::Right);
  spc_ = ctx.steps_per_cycle;
  cycles_ = ctx.measure_cycles;
  applicable_ = spc_ > 0 && cycles_ > 0 && bins_ > 0;
  if (!applicable_) return;
  motion_.begin(ctx);
  bin_steps_ = steps_per_phase_bin(spc_, bins_);
  const std::size_t cb = static_cast<std::size_t>(cycles_) * bins_;
  tang_.assign(cb, 0.0), norm_.assign(cb, 0.0), floor_.assign(cb, 0.0);
  win_steps_.assign(cycles_ * kBedWindows, 0.0);
  win_imp_.assign(cycles_ * kBedWindows, 0.0);
  bin_win_.assign(static_cast<std::size_t>(bins_) * kBedWindows, 0.0);
  down_.assign(cycles_, 0.0), up_.assign(cycles_, 0.0), net_.assign(cycles_, 0.0);
  left_.assign(cycles_, 0.0), right_.assign(cycles_, 0.0), vertical_.assign(cycles_, 0.0);
  steps_seen_.assign(cycles_, 0);
  cyc_ft_.assign(spc_, 0.0);
  cyc_win_.assign(spc_, 0);
  shift_imp_.assign(static_cast<std::size_t>(cycles_) * kEdgeShifts * kBedWindows, 0.0);
}

namespace {
constexpr const char* kShiftNames[4] = {"landing_minus_5deg", "landing_plus_5deg", "impact_end_minus_5deg",
                                        "impact_end_plus_5deg"};
}  // namespace

void WallShear::close_cycle(long c) {
  // Each impact run [s, e) of the cycle, relabelled with one edge moved by delta steps (5 degrees):
  // the landing earlier (flight steps before it become impact) or later (its first steps become
  // flight), the impact's end earlier (its last steps become rest) or later (rest steps after it
  // become impact). Runs are cut at the cycle's ends.
  const long delta = std::max(1L, std::lround(5.0 * spc_ / 360.0));
  const int F = static_cast<int>(BedWindow::Flight), I = static_cast<int>(BedWindow::Impact),
            R = static_cast<int>(BedWindow::Rest);
  std::vector<unsigned char> lab(spc_);
  for (int v = 0; v < kEdgeShifts; ++v) {
    lab = cyc_win_;
    for (long k = 0; k < spc_;) {
      if (cyc_win_[k] != I) {
        ++k;
        continue;
      }
      long e = k;
      while (e < spc_ && cyc_win_[e] == I) ++e;
      const long st = k;
      if (v == 0) {
        for (long q = std::max(0L, st - delta); q < st; ++q)
          if (cyc_win_[q] == F) lab[q] = I;
      } else if (v == 1) {
        for (long q = st; q < std::min(e, st + delta); ++q) lab[q] = F;
      } else if (v == 2) {
        for (long q = std::max(st, e - delta); q < e; ++q) lab[q] = R;
      } else {
        for (long q = e; q < std::min(spc_, e + delta) && cyc_win_[q] == R; ++q) lab[q] = I;
      }
      k = e;
    }
    double* out = &shift_imp_[(static_cast<std::size_t>(c) * kEdgeShifts + v) * kBedWindows];
    for (long q = 0; q < spc_; ++q) out[lab[q]] += cyc_ft_[q];
  }
}

void WallShear::on_step(const StepSample& s) {
  if (!applicable_ || !s.loads || s.cycle < 0 || s.cycle >= cycles_) return;
  motion_.on_step(s);
  const WallLoads& l = *s.loads;
  // Along each wall, positive up it (the lab's fy for a vertical wall), and normal to it.
  const double ft_l = along(left_frame_, l[Wall::Left]), ft_r = along(right_frame_, l[Wall::Right]);
  const double ft = ft_l + ft_r;
  const double fn = std::abs(normal(left_frame_, l[Wall::Left])) + std::abs(normal(right_frame_, l[Wall::Right]));
  const long c = s.cycle;
  const int b = phase_bin_of_step(s.step_in_cycle, spc_, bins_);
  const std::size_t k = static_cast<std::size_t>(c) * bins_ + b;
  tang_[k] += ft, norm_[k] += fn, floor_[k] += l[Wall::Floor].fy;
  const double dt = ctx_.dt;
  (ft < 0 ? down_[c] : up_[c]) += std::abs(ft) * dt;
  net_[c] += ft * dt;
  left_[c] += ft_l * dt, right_[c] += ft_r * dt;
  // The lab-vertical force of the side walls on the bed: on a leaning wall the normal load has an
  // upward part (sin theta), which the along-wall drag leaves out.
  vertical_[c] += (l[Wall::Left].fy + l[Wall::Right].fy) * dt;
  const int w = static_cast<int>(motion_.window());
  win_steps_[c * kBedWindows + w] += 1;
  win_imp_[c * kBedWindows + w] += ft * dt;
  bin_win_[static_cast<std::size_t>(b) * kBedWindows + w] += 1;
  const long q = s.step_in_cycle - 1;
  if (q >= 0 && q < spc_) cyc_ft_[q] = ft * dt, cyc_win_[q] = static_cast<unsigned char>(w);
  if (++steps_seen_[c] == spc_) close_cycle(c);
}

nlohmann::json WallShear::finish() {
  nlohmann::json j;
  j["applicable"] = applicable_;
  if (!applicable_) {
    j["reason"] = "no vibration cycles (static scene)";
    return j;
  }
  std::vector<long> done;
  for (long c = 0; c < cycles_; ++c)
    if (steps_seen_[c] == spc_) done.push_back(c);
  const double T = spc_ * ctx_.dt, Mg = ctx_.bed_mass * ctx_.gravity;
  auto series = [&](auto f) {
    std::vector<double> v;
    for (long c : done) v.push_back(f(c));
    return v;
  };
  // Phase profiles.
  std::vector<Estimate> tang(bins_), norm(bins_), flo(bins_);
  std::vector<double> tv(bins_), nv(bins_), fv(bins_);
  for (int b = 0; b < bins_; ++b) {
    const double n = static_cast<double>(std::max(1L, bin_steps_[b]));
    auto at = [&](const std::vector<double>& v) {
      return series([&](long c) { return bin_steps_[b] > 0 ? v[c * bins_ + b] / n : kNaN; });
    };
    tang[b] = block_mean(at(tang_)), norm[b] = block_mean(at(norm_)), flo[b] = block_mean(at(floor_));
    tv[b] = tang[b].value, nv[b] = norm[b].value, fv[b] = flo[b].value;
  }
  const Estimate down = block_mean(series([&](long c) { return down_[c]; }));
  const Estimate up = block_mean(series([&](long c) { return up_[c]; }));
  const Estimate ratio = block_ratio(series([&](long c) { return down_[c]; }), series([&](long c) { return up_[c]; }));
  const Estimate net = block_mean(series([&](long c) { return net_[c] / T; }));
  const Estimate net_left = block_mean(series([&](long c) { return left_[c] / T; }));
  const Estimate net_right = block_mean(series([&](long c) { return right_[c] / T; }));
  const Estimate net_vertical = block_mean(series([&](long c) { return vertical_[c] / T; }));
  Estimate win_net[kBedWindows], win_deg[kBedWindows];
  for (int w = 0; w < kBedWindows; ++w) {
    win_net[w] = block_mean(series([&](long c) { return win_imp_[c * kBedWindows + w] / T; }));
    win_deg[w] = block_mean(series([&](long c) { return win_steps_[c * kBedWindows + w] * 360.0 / spc_; }));
  }
  // Edge shifts of the event windows.
  Estimate shift_net[kEdgeShifts][kBedWindows];
  for (int v = 0; v < kEdgeShifts; ++v)
    for (int w = 0; w < kBedWindows; ++w)
      shift_net[v][w] = block_mean(series([&](long c) {
        return shift_imp_[(static_cast<std::size_t>(c) * kEdgeShifts + v) * kBedWindows + w] / T;
      }));
  // Fixed phase windows: each bin belongs to the event window that holds most of its steps; the
  // same bins in every cycle. Variants move each boundary between windows by one bin (5 degrees).
  std::vector<int> bin_label(bins_, static_cast<int>(BedWindow::Rest));
  for (int b = 0; b < bins_; ++b) {
    const double* bw = &bin_win_[static_cast<std::size_t>(b) * kBedWindows];
    bin_label[b] = static_cast<int>(std::max_element(bw, bw + kBedWindows) - bw);
  }
  auto fixed_split = [&](const std::vector<int>& label, Estimate* out) {
    for (int w = 0; w < kBedWindows; ++w)
      out[w] = block_mean(series([&](long c) {
        double sum = 0;
        for (int b = 0; b < bins_; ++b)
          if (label[b] == w) sum += tang_[static_cast<std::size_t>(c) * bins_ + b] * ctx_.dt;
        return sum / T;
      }));
  };
  Estimate fixed_net[kBedWindows];
  fixed_split(bin_label, fixed_net);
  std::vector<std::vector<int>> fixed_variants;
  for (int b = 0; b < bins_; ++b) {
    const int a = bin_label[(b + bins_ - 1) % bins_], z = bin_label[b];
    if (a == z) continue;
    // Boundary between bin b-1 (window a) and bin b (window z): move it one bin either way.
    std::vector<int> earlier = bin_label, later = bin_label;
    earlier[(b + bins_ - 1) % bins_] = z;
    later[b] = a;
    fixed_variants.push_back(earlier), fixed_variants.push_back(later);
  }
  double fixed_max_change[kBedWindows] = {0, 0, 0};
  for (const auto& lab : fixed_variants) {
    Estimate e[kBedWindows];
    fixed_split(lab, e);
    for (int w = 0; w < kBedWindows; ++w)
      fixed_max_change[w] = std::max(fixed_max_change[w], std::abs(e[w].value - fixed_net[w].value));
  }
  int bmin = -1, bmax = -1;
  for (int b = 0; b < bins_; ++b) {
    if (!std::isfinite(tv[b])) continue;
    if (bmin < 0 || tv[b] < tv[bmin]) bmin = b;
    if (bmax < 0 || tv[b] > tv[bmax]) bmax = b;
  }
  const std::vector<double> centres = phase_bin_centres_deg(bins_);
  const double peak_down = bmin >= 0 ? std::max(0.0, -tv[bmin]) : kNaN;
  const double peak_up = bmax >= 0 ? std::max(0.0, tv[bmax]) : kNaN;

  j["definition"] = "docs/observables.md#wall_shear (v2.1)";
  j["cycles"] = static_cast<long>(done.size());
  j["bins"] = bins_;
  j["bed_weight_N"] = Mg;
  j["phase_deg"] = centres;
  j["tangential_N"] = num_array(tv);
  j["normal_N"] = num_array(nv);
  j["floor_N"] = num_array(fv);
  nlohmann::json tci = nlohmann::json::array(), nci = nlohmann::json::array();
  for (int b = 0; b < bins_; ++b) tci.push_back(interval_json(tang[b])), nci.push_back(interval_json(norm[b]));
  j["tangential_ci95_N"] = tci;
  j["normal_ci95_N"] = nci;
  j["net_tangential_N"] = num(net.value);
  j["net_over_Mg"] = num(Mg > 0 ? net.value / Mg : kNaN);
  j["net_ci95"] = interval_json(net);
  j["net_left_N"] = num(net_left.value);
  j["net_right_N"] = num(net_right.value);
  j["ci95"]["net_left_N"] = interval_json(net_left);
  j["ci95"]["net_right_N"] = interval_json(net_right);
  j["net_vertical_N"] = num(net_vertical.value);
  j["net_vertical_over_Mg"] = num(Mg > 0 ? net_vertical.value / Mg : kNaN);
  j["ci95"]["net_vertical_N"] = interval_json(net_vertical);
  j["ci95"]["net_vertical_over_Mg"] = Mg > 0 ? interval_json(Estimate{net_vertical.value / Mg, net_vertical.se / Mg,
                                                                       net_vertical.lo / Mg, net_vertical.hi / Mg})
                                             : nlohmann::json(nullptr);
  j["impulse_down_Ns"] = num(down.value);
  j["impulse_up_Ns"] = num(up.value);
  j["down_up_ratio"] = num(ratio.value);
  for (int w = 0; w < kBedWindows; ++w) {
    j["net_by_window"][window_name(BedWindow(w))] = num(win_net[w].value);
    j["window_deg"][window_name(BedWindow(w))] = num(win_deg[w].value);
    j["ci95"]["net_by_window"][window_name(BedWindow(w))] = interval_json(win_net[w]);
    j["ci95"]["window_deg"][window_name(BedWindow(w))] = interval_json(win_deg[w]);
  }
  // The split's sensitivity to its window edges.
  for (int w = 0; w < kBedWindows; ++w) {
    const char* wn = window_name(BedWindow(w));
    double change = 0;
    for (int v = 0; v < kEdgeShifts; ++v) {
      j["net_by_window_edge_shift"][kShiftNames[v]][wn] = num(shift_net[v][w].value);
      change = std::max(change, std::abs(shift_net[v][w].value - win_net[w].value));
    }
    const double half = win_net[w].has_interval() ? 0.5 * (win_net[w].hi - win_net[w].lo) : kNaN;
    j["edge_shift"]["max_change_N"][wn] = num(change);
    j["edge_shift"]["ci95_half_width_N"][wn] = num(half);
    j["edge_shift"]["within_ci95"][wn] = std::isfinite(half) ? nlohmann::json(change <= half) : nullptr;
    j["net_by_fixed_window"][wn] = num(fixed_net[w].value);
    j["ci95"]["net_by_fixed_window"][wn] = interval_json(fixed_net[w]);
    j["fixed_window_deg"][wn] = std::count(bin_label.begin(), bin_label.end(), w) * 360.0 / bins_;
    const double fhalf = fixed_net[w].has_interval() ? 0.5 * (fixed_net[w].hi - fixed_net[w].lo) : kNaN;
    j["fixed_window_edge_shift"]["max_change_N"][wn] = num(fixed_max_change[w]);
    j["fixed_window_edge_shift"]["within_ci95"][wn] =
        std::isfinite(fhalf) ? nlohmann::json(fixed_max_change[w] <= fhalf) : nullptr;
  }
  j["edge_shift"]["shift_deg"] = 5.0;
  j["peak_down_N"] = num(peak_down);
  j["peak_up_N"] = num(peak_up);
  j["peak_down_phase_deg"] = bmin >= 0 ? num(centres[bmin]) : nullptr;
  j["peak_up_phase_deg"] = bmax >= 0 ? num(centres[bmax]) : nullptr;
  j["peak_down_over_Mg"] = num(Mg > 0 ? peak_down / Mg : kNaN);
  j["peak_up_over_Mg"] = num(Mg > 0 ? peak_up / Mg : kNaN);
  j["ci95"]["net_tangential_N"] = interval_json(net);
  j["ci95"]["impulse_down_Ns"] = interval_json(down);
  j["ci95"]["impulse_up_Ns"] = interval_json(up);
  j["ci95"]["down_up_ratio"] = interval_json(ratio);
  j["ci95"]["peak_down_N"] = bmin >= 0 ? interval_json(Estimate{-tv[bmin], kNaN, -tang[bmin].hi, -tang[bmin].lo})
                                       : nlohmann::json(nullptr);
  j["ci95"]["peak_up_N"] = bmax >= 0 ? interval_json(tang[bmax]) : nlohmann::json(nullptr);
  j["bed_motion"] = {{"landings", motion_.landings()},
                     {"impacts_capped_at_90deg", motion_.capped_impacts()},
                     {"momentum_anchors", motion_.anchors()},
                     {"max_anchor_residual_over_MgT", motion_.max_anchor_residual()},
                     {"impact_end_floor_excess_fraction", BedMotion::kImpactEndFraction}};
  j["file"] = "wall_shear.csv";

  CsvText csv({"phase_deg", "tangential_N", "tangential_lo_N", "tangential_hi_N", "normal_N", "normal_lo_N",
               "normal_hi_N", "floor_N", "flight_fraction", "impact_fraction", "rest_fraction"});
  for (int b = 0; b < bins_; ++b) {
    const double* bw = &bin_win_[static_cast<std::size_t>(b) * kBedWindows];
    const double tot = std::max(1.0, bw[0] + bw[1] + bw[2]);
    csv.row({centres[b], tv[b], tang[b].lo, tang[b].hi, nv[b], norm[b].lo, norm[b].hi, fv[b], bw[0] / tot,
             bw[1] / tot, bw[2] / tot});
  }
  csv_ = csv.str();
  return j;
}

std::vector<std::pair<std::string, std::string>> WallShear::files() const {
  if (csv_.empty()) return {};
  return {{"wall_shear.csv", csv_}};
}

}  // namespace shaker
