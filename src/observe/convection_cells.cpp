#include "observe/convection_cells.h"

#include <algorithm>
#include <cmath>

#include "observe/csv_text.h"

namespace shaker {

namespace {

/// The 95th percentile (nearest rank) of the particle tops above the floor.
double p95_top(const Frame& f) {
  std::vector<double> top;
  const ParticleState& s = *f.state;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (std::isfinite(s.y[i])) top.push_back(s.y[i] - f.container.y + 0.5 * s.d[i]);
  if (top.empty()) return 0;
  const std::size_t k = static_cast<std::size_t>(std::ceil(0.95 * top.size())) - 1;
  std::nth_element(top.begin(), top.begin() + k, top.end());
  return top[k];
}

/// Vertex offset (in node units, |offset| <= 0.5) of the parabola through (-1, a), (0, b), (1, c).
double parabola_offset(double a, double b, double c) {
  const double den = a - 2 * b + c;
  if (den == 0 || !std::isfinite(den)) return 0;
  return std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
}

}  // namespace

void ConvectionCells::begin(const RunContext& ctx) {
  *this = ConvectionCells();
  ctx_ = ctx;
  applicable_ = ctx.steps_per_cycle > 0 && ctx.measure_cycles > 0 && ctx.width > 0 && ctx.d_mean > 0;
  if (!applicable_) return;
  plan_ = BlockPlan(ctx.measure_cycles);
  block_cycles_.assign(plan_.blocks(), 0.0);
}

void ConvectionCells::make_grid(const Frame& f) {
  const double d = ctx_.d_mean;
  double top = ctx_.settled_height;
  const ParticleState& s = *f.state;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (std::isfinite(s.y[i])) top = std::max(top, s.y[i] - f.container.y + 0.5 * s.d[i]);
  dl_ = kLineSpacingOverD * d;
  nl_ = std::max(1, static_cast<int>(std::ceil(1.25 * top / dl_)));
  nxb_ = std::max(2, static_cast<int>(std::lround(ctx_.width / (kLineSpacingOverD * d))));
  dx_ = ctx_.width / nxb_;
  const std::size_t n = static_cast<std::size_t>(plan_.blocks()) * nl_ * nxb_;
  up_.assign(n, 0);
  down_.assign(n, 0);
  if (ctx_.settled_height > 0) {
    H_ = ctx_.settled_height, H_source_ = "run_context.settled_height";
  } else {
    H_ = p95_top(f), H_source_ = "first_frame_p95_particle_top";
  }
  band_.begin(ctx_.width, d, H_, ctx_.measure_cycles);
  if (ctx_.scene) band_.set_walls(side_wall_frame(ctx_.scene->container, Wall::Left), side_wall_frame(ctx_.scene->container, Wall::Right));
}

void ConvectionCells::add_segment(int b, double x0, double y0, double x1, double y1) {
  if (y1 == y0) return;
  const double lo = std::min(y0, y1), hi = std::max(y0, y1);
  // Lines y_j = (j + 1) dl with lo < y_j <= hi are crossed: upward when y0 < y_j <= y1.
  const long first = static_cast<long>(std::floor(lo / dl_));       // j + 1 > lo / dl
  const long last = static_cast<long>(std::floor(hi / dl_)) - 1;    // j + 1 <= hi / dl
  const bool upward = y1 > y0;
  for (long j = std::max(0L, first); j <= std::min<long>(last, nl_ - 1); ++j) {
    const double yj = (j + 1) * dl_;
    if (!(yj > lo && yj <= hi)) continue;
    const double xc = x0 + (yj - y0) / (y1 - y0) * (x1 - x0);
    const int ix = std::clamp(static_cast<int>(std::floor(xc / dx_)), 0, nxb_ - 1);
    const std::size_t k = (static_cast<std::size_t>(b) * nl_ + j) * nxb_ + ix;
    ++(upward ? up_ : down_)[k];
  }
}

void ConvectionCells::on_frame(const Frame& f) {
  if (!applicable_ || f.step_in_cycle != 0 || !f.state) return;
  if (nxb_ == 0) make_grid(f);
  int block = -1;
  const bool paired = strobe_.on_frame(f, [&](std::size_t, double x0, double y0, double x1, double y1) {
    if (block < 0) block = plan_.block_of(strobe_.cycle());
    if (block >= 0) add_segment(block, x0, y0, x1, y1), band_.add(strobe_.cycle(), x0, y0, y1 - y0);
  });
  if (paired && block < 0) block = plan_.block_of(strobe_.cycle());
  if (paired && block >= 0) block_cycles_[block] += 1, band_.end_cycle(strobe_.cycle());
}

ConvectionCells::Counts ConvectionCells::sum_blocks(const std::vector<int>& blocks) const {
  Counts c;
  const std::size_t n = static_cast<std::size_t>(nl_) * nxb_;
  c.up.assign(n, 0.0);
  c.down.assign(n, 0.0);
  for (int b : blocks) {
    c.cycles += block_cycles_[b];
    const std::size_t off = static_cast<std::size_t>(b) * n;
    for (std::size_t k = 0; k < n; ++k) c.up[k] += up_[off + k], c.down[k] += down_[off + k];
  }
  return c;
}

std::vector<double> ConvectionCells::stream_function(const Counts& c) const {
  const int nn = nxb_ + 1;
  std::vector<double> psi(static_cast<std::size_t>(nl_) * nn, 0.0);
  if (c.cycles <= 0) return psi;
  for (int j = 0; j < nl_; ++j) {
    double* row = &psi[static_cast<std::size_t>(j) * nn];
    double acc = 0;
    for (int i = 0; i < nxb_; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * nxb_ + i;
      acc += c.up[k] - c.down[k];
      row[i + 1] = acc;
    }
    const double total = acc;
    for (int i = 0; i <= nxb_; ++i) row[i] = (row[i] - total * i / nxb_) / c.cycles;
  }
  return psi;
}

std::vector<double> ConvectionCells::smooth(const std::vector<double>& psi) const {
  const int nn = nxb_ + 1;
  const int kx = std::max(1, static_cast<int>(std::lround(kSmoothHalfWidthOverD * ctx_.d_mean / dx_)));
  const int ky = std::max(1, static_cast<int>(std::lround(kSmoothHalfWidthOverD / kLineSpacingOverD)));
  // psi vanishes on both walls and on the floor (line index -1): odd reflection there keeps the
  // box average unbiased near the boundaries; lines above the top are left out.
  auto at = [&](int i, int j, bool& valid) -> double {
    double sign = 1;
    if (i < 0) i = -i, sign = -sign;
    if (i > nxb_) i = 2 * nxb_ - i, sign = -sign;
    if (j < -1) j = -j - 2, sign = -sign;
    valid = j < nl_ && i >= 0 && i <= nxb_;
    if (!valid || j == -1) return 0;
    return sign * psi[static_cast<std::size_t>(j) * nn + i];
  };
  std::vector<double> out(psi.size(), 0.0);
  for (int j = 0; j < nl_; ++j) {
    for (int i = 0; i <= nxb_; ++i) {
      double s = 0;
      int n = 0;
      for (int dj = -ky; dj <= ky; ++dj) {
        for (int di = -kx; di <= kx; ++di) {
          bool valid = false;
          const double v = at(i + di, j + dj, valid);
          if (valid) s += v, ++n;
        }
      }
      out[static_cast<std::size_t>(j) * nn + i] = n > 0 ? s / n : 0;
    }
  }
  return out;
}

ConvectionCells::Centre ConvectionCells::find_centre(const std::vector<double>& ps, int side) const {
  const int nn = nxb_ + 1;
  const int i_lo = side == 0 ? 1 : (nxb_ + 1) / 2;
  const int i_hi = side == 0 ? nxb_ / 2 : nxb_ - 1;
  Centre c;
  int bi = -1, bj = -1;
  double best = -1;
  for (int j = 0; j < nl_; ++j) {
    for (int i = i_lo; i <= i_hi; ++i) {
      const double v = std::abs(ps[static_cast<std::size_t>(j) * nn + i]);
      if (v > best) best = v, bi = i, bj = j;
    }
  }
  if (bi < 0 || best <= 0) return c;
  auto v = [&](int i, int j) { return ps[static_cast<std::size_t>(j) * nn + i]; };
  double ox = 0, oy = 0;
  if (bi - 1 >= 0 && bi + 1 <= nxb_) ox = parabola_offset(v(bi - 1, bj), v(bi, bj), v(bi + 1, bj));
  if (bj - 1 >= 0 && bj + 1 < nl_) oy = parabola_offset(v(bi, bj - 1), v(bi, bj), v(bi, bj + 1));
  c.x = (bi + ox) * dx_;
  c.y = (bj + 1 + oy) * dl_;
  c.psi = v(bi, bj);
  c.at_search_edge = bi == i_lo || bi == i_hi || bj == 0 || bj == nl_ - 1;
  return c;
}

double ConvectionCells::cum(const std::vector<double>& v, int line, double X) const {
  // Counts of the bins left of X, the bin containing X taken pro rata.
  const double* row = &v[static_cast<std::size_t>(line) * nxb_];
  const double f = std::clamp(X / dx_, 0.0, static_cast<double>(nxb_));
  const int full = static_cast<int>(std::floor(f));
  double s = 0;
  for (int i = 0; i < full && i < nxb_; ++i) s += row[i];
  if (full < nxb_) s += (f - full) * row[full];
  return s;
}

ConvectionCells::SegmentFlux ConvectionCells::flux(const Counts& c, double w, double h, int side) const {
  SegmentFlux out;
  if (!std::isfinite(w) || !std::isfinite(h) || c.cycles <= 0) return out;
  const long j0 = std::lround(h / dl_) - 1;
  const double W = ctx_.width;
  double down = 0, up = 0, share = 0;
  int n = 0;
  for (long j = j0 - kJLinesHalf; j <= j0 + kJLinesHalf; ++j) {
    if (j < 0 || j >= nl_) continue;
    const int l = static_cast<int>(j);
    const double a = side == 0 ? 0 : W - w, b = side == 0 ? w : W;
    down += cum(c.down, l, b) - cum(c.down, l, a);
    up += cum(c.up, l, b) - cum(c.up, l, a);
    share += (w / W) * (cum(c.down, l, W) - cum(c.up, l, W));
    ++n;
  }
  if (n == 0) return out;
  out.down = down / n / c.cycles;
  out.up = up / n / c.cycles;
  out.share = share / n / c.cycles;
  return out;
}

nlohmann::json ConvectionCells::finish() {
  nlohmann::json j;
  j["applicable"] = applicable_;
  if (!applicable_) {
    j["reason"] = "no vibration cycles (static scene or no container)";
    return j;
  }
  std::vector<int> used;
  for (int b = 0; b < plan_.blocks(); ++b)
    if (block_cycles_[b] > 0) used.push_back(b);
  const double d = ctx_.d_mean, W = ctx_.width;
  auto wall_dist = [&](const Centre& c, int side) { return side == 0 ? c.x : W - c.x; };
  const Counts all = nxb_ > 0 ? sum_blocks(used) : Counts{};
  if (!used.empty()) {
    psi_ = stream_function(all);
    psi_s_ = smooth(psi_);
    // Delete-one-block replicates for the intervals of w and h.
    std::vector<Centre> loo[2];
    for (int b : used) {
      std::vector<int> rest;
      for (int k : used)
        if (k != b) rest.push_back(k);
      if (rest.empty()) continue;
      const std::vector<double> ps = smooth(stream_function(sum_blocks(rest)));
      for (int side = 0; side < 2; ++side) loo[side].push_back(find_centre(ps, side));
    }
    // Halves for the cross-fitted J: the first and the second half of the run. (Alternating blocks
    // would put every block boundary between the halves; a particle rattling across a line near a
    // boundary makes the net counts of adjacent blocks anti-correlated, which biases a cross-fit.)
    std::vector<int> half[2];
    const std::size_t first_half = (used.size() + 1) / 2;
    for (std::size_t k = 0; k < used.size(); ++k) half[k < first_half ? 0 : 1].push_back(used[k]);
    Centre hc[2][2];  // [half][side]
    for (int hf = 0; hf < 2; ++hf) {
      if (half[hf].empty()) continue;
      const std::vector<double> ps = smooth(stream_function(sum_blocks(half[hf])));
      for (int side = 0; side < 2; ++side) hc[hf][side] = find_centre(ps, side);
    }
    for (int side = 0; side < 2; ++side) {
      Cell& cell = cell_[side];
      cell.centre = find_centre(psi_s_, side);
      cell.w = wall_dist(cell.centre, side);
      cell.h = cell.centre.y;
      std::vector<double> lw, lh;
      for (const Centre& c : loo[side]) lw.push_back(wall_dist(c, side)), lh.push_back(c.y);
      cell.w_est = jackknife(cell.w, lw);
      cell.h_est = jackknife(cell.h, lh);
      const SegmentFlux fa = flux(all, cell.w, cell.h, side);
      cell.J_at_centre = fa.net();
      cell.share = fa.share;
      if (!half[0].empty() && !half[1].empty()) {
        std::vector<double> net, dn, upc, cyc;
        for (std::size_t k = 0; k < used.size(); ++k) {
          const Centre& c = hc[k < first_half ? 1 : 0][side];
          const Counts one = sum_blocks({used[k]});
          const SegmentFlux f = flux(one, wall_dist(c, side), c.y, side);
          if (!std::isfinite(f.down)) continue;
          net.push_back(f.net() * one.cycles), dn.push_back(f.down * one.cycles);
          upc.push_back(f.up * one.cycles), cyc.push_back(one.cycles);
        }
        cell.J = ratio_of_block_sums(net, cyc);
        cell.J_down = ratio_of_block_sums(dn, cyc);
        cell.J_up = ratio_of_block_sums(upc, cyc);
      } else {
        cell.J.value = fa.net(), cell.J_down.value = fa.down, cell.J_up.value = fa.up;
      }
      cell.J_direction = cell.J.above_zero() ? "down" : cell.J.below_zero() ? "up" : "none";
      cell.band = band_.reading(side);
      cell.direction = cell.band.direction;
    }
  }

  j["definition"] = "docs/observables.md#convection (v2)";
  j["cycles"] = all.cycles;
  j["line_spacing_m"] = dl_;
  j["xbin_m"] = dx_;
  j["lines"] = nl_;
  j["H_m"] = H_;
  j["H_over_d"] = H_ / d;
  j["H_source"] = H_source_;
  j["file"] = "stream_function.csv";
  j["band"] = {{"width_over_d", WallBandFlux::kBandWidthOverD},
               {"depth_low_over_H", WallBandFlux::kDepthLowOverH},
               {"depth_high_over_H", WallBandFlux::kDepthHighOverH},
               {"row_over_d", WallBandFlux::kRowOverD}};
  for (int side = 0; side < 2; ++side) {
    const Cell& c = cell_[side];
    nlohmann::json& o = j[side == 0 ? "left" : "right"];
    const double Hs = H_ > 0 ? H_ : kNaN;
    o["direction"] = c.direction;
    o["J_direction"] = c.J_direction;
    o["band_dy_rel_over_d_per_cycle"] = num(c.band.dy_rel.value / d);
    o["band_flux_down_per_cycle"] = num(c.band.flux_down.value);
    o["band_particles"] = num(c.band.particles.value);
    o["w_over_d"] = num(c.w / d);
    o["h_over_d"] = num(c.h / d);
    o["h_over_H"] = num(c.h / Hs);
    o["J_per_cycle"] = num(c.J.value);
    o["J_down_per_cycle"] = num(c.J_down.value);
    o["J_up_per_cycle"] = num(c.J_up.value);
    o["J_over_w_d"] = num(c.J.value / (c.w / d));
    o["J_at_centre_per_cycle"] = num(c.J_at_centre);
    o["compaction_share_per_cycle"] = num(c.share);
    o["x_centre_m"] = num(c.centre.x);
    o["y_centre_m"] = num(c.centre.y);
    o["psi_centre_per_cycle"] = num(c.centre.psi);
    o["centre_at_search_edge"] = c.centre.at_search_edge;
    auto scaled = [](Estimate e, double s) {
      e.value /= s, e.lo /= s, e.hi /= s, e.se /= s;
      return e;
    };
    o["ci95"]["band_dy_rel_over_d_per_cycle"] = interval_json(scaled(c.band.dy_rel, d));
    o["ci95"]["band_flux_down_per_cycle"] = interval_json(c.band.flux_down);
    o["ci95"]["w_over_d"] = interval_json(scaled(c.w_est, d));
    o["ci95"]["h_over_d"] = interval_json(scaled(c.h_est, d));
    o["ci95"]["h_over_H"] = interval_json(scaled(c.h_est, Hs));
    o["ci95"]["J_per_cycle"] = interval_json(c.J);
    o["ci95"]["J_down_per_cycle"] = interval_json(c.J_down);
    o["ci95"]["J_up_per_cycle"] = interval_json(c.J_up);
    o["ci95"]["J_over_w_d"] = interval_json(scaled(c.J, c.w / d));
  }
  if (!psi_.empty()) {
    CsvText csv({"x_m", "y_m", "psi_per_cycle", "psi_smoothed_per_cycle"});
    const int nn = nxb_ + 1;
    for (int l = 0; l < nl_; ++l)
      for (int i = 0; i <= nxb_; ++i) {
        const std::size_t k = static_cast<std::size_t>(l) * nn + i;
        csv.row({i * dx_, (l + 1) * dl_, psi_[k], psi_s_[k]});
      }
    csv_ = csv.str();
  }
  return j;
}

std::vector<std::pair<std::string, std::string>> ConvectionCells::files() const {
  if (csv_.empty()) return {};
  return {{"stream_function.csv", csv_}};
}

}  // namespace shaker
