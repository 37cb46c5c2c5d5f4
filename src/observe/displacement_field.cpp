#include "observe/displacement_field.h"

#include <algorithm>
#include <cmath>

#include "observe/csv_text.h"

namespace shaker {

void DisplacementField::begin(const RunContext& ctx) {
  *this = DisplacementField();
  ctx_ = ctx;
  applicable_ = ctx.steps_per_cycle > 0 && ctx.measure_cycles > 0 && ctx.width > 0 && ctx.d_mean > 0;
  if (!applicable_) return;
  plan_ = BlockPlan(ctx.measure_cycles);
  cycle_n_.assign(ctx.measure_cycles, 0.0);
  cycle_dx_.assign(ctx.measure_cycles, 0.0);
  cycle_dy_.assign(ctx.measure_cycles, 0.0);
  band_n_.assign(3 * ctx.measure_cycles, 0.0);
  band_dy_.assign(3 * ctx.measure_cycles, 0.0);
}

void DisplacementField::make_grid(const Frame& f) {
  const double d = ctx_.d_mean;
  double top = ctx_.settled_height;
  const ParticleState& s = *f.state;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (std::isfinite(s.y[i])) top = std::max(top, s.y[i] - f.container.y + 0.5 * s.d[i]);
  nx_ = std::max(1, static_cast<int>(std::lround(ctx_.width / (kBinOverD * d))));
  bx_ = ctx_.width / nx_;
  by_ = kBinOverD * d;
  ny_ = std::max(1, static_cast<int>(std::ceil(1.25 * top / by_)));
  acc_.assign(static_cast<std::size_t>(plan_.blocks()) * nx_ * ny_ * 3, 0.0);
}

void DisplacementField::on_frame(const Frame& f) {
  if (!applicable_ || f.step_in_cycle != 0 || !f.state) return;
  if (nx_ == 0) make_grid(f);
  const double w = ctx_.width, band = 3 * ctx_.d_mean;
  strobe_.on_frame(f, [&](std::size_t, double x0, double y0, double x1, double y1) {
    const long c = strobe_.cycle();
    const int b = plan_.block_of(c);
    if (b < 0) return;
    const double dx = x1 - x0, dy = y1 - y0;
    cycle_n_[c] += 1, cycle_dx_[c] += dx, cycle_dy_[c] += dy;
    const int k = x0 < band ? 0 : x0 > w - band ? 2 : (x0 > w / 3 && x0 < 2 * w / 3) ? 1 : -1;
    if (k >= 0) band_n_[3 * c + k] += 1, band_dy_[3 * c + k] += dy;
    const int ix = static_cast<int>(std::floor(x0 / bx_)), iy = static_cast<int>(std::floor(y0 / by_));
    if (ix < 0 || ix >= nx_ || iy < 0 || iy >= ny_) {
      ++outside_;
      return;
    }
    double* a = &acc_[((static_cast<std::size_t>(b) * ny_ + iy) * nx_ + ix) * 3];
    a[0] += 1, a[1] += dx, a[2] += dy;
  });
}

nlohmann::json DisplacementField::finish() {
  nlohmann::json j;
  j["applicable"] = applicable_;
  if (!applicable_) {
    j["reason"] = "no vibration cycles (static scene or no container)";
    return j;
  }
  const int nb = plan_.blocks();
  const std::size_t bins = static_cast<std::size_t>(nx_) * ny_;
  out_.assign(bins, Bin{});
  CsvText csv({"ix", "iy", "x_m", "y_m", "n", "dx_m", "dy_m", "se_dx_m", "se_dy_m"});
  std::vector<double> n(nb), sx(nb), sy(nb);
  long samples = 0;
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const std::size_t k = static_cast<std::size_t>(iy) * nx_ + ix;
      for (int b = 0; b < nb; ++b) {
        const double* a = &acc_[(b * bins + k) * 3];
        n[b] = a[0], sx[b] = a[1], sy[b] = a[2];
      }
      Bin& o = out_[k];
      o.x = (ix + 0.5) * bx_, o.y = (iy + 0.5) * by_;
      for (double v : n) o.n += static_cast<long>(v);
      samples += o.n;
      if (o.n > 0) {
        const Estimate ex = ratio_of_block_sums(sx, n), ey = ratio_of_block_sums(sy, n);
        o.dx = ex.value, o.dy = ey.value, o.se_dx = ex.se, o.se_dy = ey.se;
      }
      csv.row({double(ix), double(iy), o.x, o.y, double(o.n), o.dx, o.dy, o.se_dx, o.se_dy});
    }
  }
  csv_ = csv.str();

  // Only cycles whose pair of frames arrived count (a failed run ends early).
  std::vector<double> cn, cdx, cdy;
  for (long c = 0; c < ctx_.measure_cycles; ++c)
    if (cycle_n_[c] > 0) cn.push_back(cycle_n_[c]), cdx.push_back(cycle_dx_[c]), cdy.push_back(cycle_dy_[c]);
  const Estimate mdx = block_ratio(cdx, cn), mdy = block_ratio(cdy, cn);
  j["file"] = "displacement_field.csv";
  j["columns"] = {"ix", "iy", "x_m", "y_m", "n", "dx_m", "dy_m", "se_dx_m", "se_dy_m"};
  j["bin_d"] = kBinOverD;
  j["bin_x_m"] = bx_;
  j["bin_y_m"] = by_;
  j["nx"] = nx_;
  j["ny"] = ny_;
  j["d_mean_m"] = ctx_.d_mean;
  j["cycles"] = static_cast<long>(cn.size());
  j["samples"] = samples;
  j["outside_grid"] = outside_;
  j["mean_dx_per_cycle_m"] = num(mdx.value);
  j["mean_dy_per_cycle_m"] = num(mdy.value);
  j["ci95"]["mean_dx_per_cycle_m"] = interval_json(mdx);
  j["ci95"]["mean_dy_per_cycle_m"] = interval_json(mdy);
  // Diagnostic only (biased by compaction; the convection direction uses convection.J).
  const char* band_names[3] = {"left_3d", "middle_third", "right_3d"};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> bn, bd;
    for (long c = 0; c < ctx_.measure_cycles; ++c)
      if (cycle_n_[c] > 0) bn.push_back(band_n_[3 * c + k]), bd.push_back(band_dy_[3 * c + k]);
    const Estimate e = block_ratio(bd, bn);
    j["band_dy_per_cycle_m"][band_names[k]] = num(e.value);
    j["ci95"]["band_dy_per_cycle_m"][band_names[k]] = interval_json(e);
  }
  return j;
}

std::vector<std::pair<std::string, std::string>> DisplacementField::files() const {
  if (!applicable_) return {};
  return {{"displacement_field.csv", csv_}};
}

}  // namespace shaker
