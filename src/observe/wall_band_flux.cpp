#include "observe/wall_band_flux.h"

#include <algorithm>
#include <cmath>

namespace shaker {

void WallBandFlux::begin(double W, double d, double H, long cycles) {
  *this = WallBandFlux();
  W_ = W;
  left_ = SideWallFrame{}, right_ = SideWallFrame{-1, 0, 0, 1, W};
  band_ = kBandWidthOverD * d;
  y_lo_ = kDepthLowOverH * H;
  y_hi_ = kDepthHighOverH * H;
  row_ = kRowOverD * d;
  rows_ = std::max(1, static_cast<int>(std::ceil((y_hi_ - y_lo_) / row_)));
  row_n_.assign(rows_, 0.0), row_dy_.assign(rows_, 0.0);
  for (int s = 0; s < 2; ++s) {
    band_n_[s].assign(rows_, 0.0), band_dy_[s].assign(rows_, 0.0);
    num_[s].assign(std::max(0L, cycles), kNaN), den_[s].assign(std::max(0L, cycles), kNaN);
  }
}

void WallBandFlux::add(long cycle, double x0, double y0, double dy) {
  if (cycle < 0 || cycle >= static_cast<long>(num_[0].size())) return;
  if (!(y0 >= y_lo_ && y0 < y_hi_)) return;
  const int r = std::min(rows_ - 1, static_cast<int>((y0 - y_lo_) / row_));
  row_n_[r] += 1, row_dy_[r] += dy;
  const int side = left_.distance(x0, y0) < band_ ? 0 : right_.distance(x0, y0) < band_ ? 1 : -1;
  if (side >= 0) band_n_[side][r] += 1, band_dy_[side][r] += dy;
}

void WallBandFlux::end_cycle(long cycle) {
  if (cycle < 0 || cycle >= static_cast<long>(num_[0].size())) return;
  for (int s = 0; s < 2; ++s) {
    double num = 0, den = 0;
    for (int r = 0; r < rows_; ++r) {
      if (band_n_[s][r] == 0) continue;
      num += band_dy_[s][r] - band_n_[s][r] * row_dy_[r] / row_n_[r];
      den += band_n_[s][r];
    }
    num_[s][cycle] = num, den_[s][cycle] = den;
    std::fill(band_n_[s].begin(), band_n_[s].end(), 0.0);
    std::fill(band_dy_[s].begin(), band_dy_[s].end(), 0.0);
  }
  std::fill(row_n_.begin(), row_n_.end(), 0.0);
  std::fill(row_dy_.begin(), row_dy_.end(), 0.0);
}

WallBandFlux::Reading WallBandFlux::reading(int side) const {
  Reading out;
  const double depth = y_hi_ - y_lo_;
  std::vector<double> num, den, flux;
  for (std::size_t c = 0; c < num_[side].size(); ++c) {
    if (!std::isfinite(num_[side][c])) continue;
    num.push_back(num_[side][c]), den.push_back(den_[side][c]);
    // Particles crossing a horizontal segment of the band per cycle, averaged over the band's
    // depth: sum over its particles of their (relative) displacement divided by the depth.
    flux.push_back(depth > 0 ? -num_[side][c] / depth : kNaN);
  }
  out.dy_rel = block_ratio(num, den);
  out.flux_down = block_mean(flux);
  out.particles = block_mean(den);
  out.direction = out.dy_rel.below_zero() ? "down" : out.dy_rel.above_zero() ? "up" : "none";
  return out;
}

}  // namespace shaker
