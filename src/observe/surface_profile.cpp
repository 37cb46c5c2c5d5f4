#include "observe/surface_profile.h"

#include <algorithm>
#include <cmath>

#include "observe/csv_text.h"
#include "observe/surface_waves.h"
#include "scene/side_wall_frame.h"

namespace shaker {

void SurfaceProfile::begin(const RunContext& ctx) {
  *this = SurfaceProfile();
  ctx_ = ctx;
  applicable_ = ctx.steps_per_cycle > 0 && ctx.measure_cycles > 0 && ctx.scene && ctx.d_mean > 0 &&
                ctx.settled_height > 0;
  if (!applicable_) return;
  const ContainerSpec& c = ctx.scene->container;
  const double h = ctx.settled_height;
  x_left_ = left_face_x(c, h);
  const double span = right_face_x(c, h) - x_left_;
  columns_ = std::max(3 * kWallColumns, static_cast<int>(std::lround(span / (kColumnOverD * ctx.d_mean))));
  column_width_ = span / columns_;
  top_.assign(static_cast<std::size_t>(ctx.measure_cycles) * columns_, kNaN);
}

void SurfaceProfile::on_frame(const Frame& f) {
  // The closing frame (cycle = measure_cycles) belongs to no measured cycle.
  if (!applicable_ || !f.state || f.step_in_cycle != 0 || f.cycle < 0 || f.cycle >= ctx_.measure_cycles) return;
  const ParticleState& s = *f.state;
  double* top = &top_[static_cast<std::size_t>(f.cycle) * columns_];
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    const int k = static_cast<int>(std::floor((s.x[i] - x_left_) / column_width_));
    if (k < 0 || k >= columns_) continue;  // above H a leaning wall's face lies beyond the span
    const double t = s.y[i] - f.container.y + 0.5 * s.d[i];
    if (!(top[k] >= t)) top[k] = t;  // NaN (empty so far) compares false
  }
}

nlohmann::json SurfaceProfile::finish() {
  nlohmann::json j;
  j["applicable"] = applicable_;
  if (!applicable_) {
    j["reason"] = "no vibration cycles, or no settled height to place the columns";
    return j;
  }
  const long cycles = ctx_.measure_cycles;
  const double d = ctx_.d_mean;
  auto at = [&](long c, int k) { return top_[static_cast<std::size_t>(c) * columns_ + k]; };
  // Per cycle: the mean of the columns [k0, k1) that hold a disc (NaN when none does).
  auto mean_of = [&](long c, int k0, int k1) {
    double s = 0;
    int n = 0;
    for (int k = k0; k < k1; ++k)
      if (std::isfinite(at(c, k))) s += at(c, k), ++n;
    return n > 0 ? s / n : kNaN;
  };
  const int mid0 = columns_ / 3, mid1 = columns_ - columns_ / 3;
  std::vector<double> centre(cycles), left(cycles), right(cycles), heap(cycles);
  for (long c = 0; c < cycles; ++c) {
    centre[c] = mean_of(c, mid0, mid1) / d;
    left[c] = mean_of(c, 0, kWallColumns) / d;
    right[c] = mean_of(c, columns_ - kWallColumns, columns_) / d;
    heap[c] = centre[c] - 0.5 * (left[c] + right[c]);
  }
  const Estimate e_heap = block_mean(heap), e_c = block_mean(centre), e_l = block_mean(left), e_r = block_mean(right);
  long seen = 0;
  for (long c = 0; c < cycles; ++c) seen += std::isfinite(centre[c]);

  j["definition"] = "docs/observables.md#surface_profile (v2.1)";
  j["cycles"] = seen;
  j["columns"] = columns_;
  j["column_width_m"] = column_width_;
  j["span_m"] = {x_left_, x_left_ + columns_ * column_width_};
  j["centre_columns"] = {mid0, mid1 - 1};
  j["wall_columns"] = kWallColumns;
  j["heap_over_d"] = num(e_heap.value);
  j["centre_over_d"] = num(e_c.value);
  j["left_over_d"] = num(e_l.value);
  j["right_over_d"] = num(e_r.value);
  j["ci95"]["heap_over_d"] = interval_json(e_heap);
  j["ci95"]["centre_over_d"] = interval_json(e_c);
  j["ci95"]["left_over_d"] = interval_json(e_l);
  j["ci95"]["right_over_d"] = interval_json(e_r);
  // f/2 waves flip every cycle, f/4 waves (over a bed of period 2) every other one.
  const SurfaceWaves w1 = surface_waves(top_, cycles, columns_, d, 1), w2 = surface_waves(top_, cycles, columns_, d, 2);
  j["standing_waves"] = w1.standing_waves || w2.standing_waves;
  j["wave_lag1_pattern_correlation"] = num(w1.pattern_correlation.value);
  j["wave_lag2_pattern_correlation"] = num(w2.pattern_correlation.value);
  j["ci95"]["wave_lag1_pattern_correlation"] = interval_json(w1.pattern_correlation);
  j["ci95"]["wave_lag2_pattern_correlation"] = interval_json(w2.pattern_correlation);
  j["wave_pattern_rms_over_d"] = num(w1.pattern_rms_over_d);
  j["file"] = "surface_profile.csv";

  CsvText csv({"column", "x_m", "height_m", "lo_m", "hi_m", "cycles"});
  std::vector<double> col(cycles);
  for (int k = 0; k < columns_; ++k) {
    for (long c = 0; c < cycles; ++c) col[c] = at(c, k);
    const Estimate e = block_mean(col);
    csv.row({double(k), x_left_ + (k + 0.5) * column_width_, e.value, e.lo, e.hi, double(e.samples)});
  }
  csv_ = csv.str();
  return j;
}

std::vector<std::pair<std::string, std::string>> SurfaceProfile::files() const {
  if (csv_.empty()) return {};
  return {{"surface_profile.csv", csv_}};
}

}  // namespace shaker
