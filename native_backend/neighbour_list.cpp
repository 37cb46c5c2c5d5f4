#include "native_backend/neighbour_list.h"

#include <algorithm>
#include <cmath>

namespace shaker::native {

bool NeighbourList::needs_rebuild(const std::vector<double>& x, const std::vector<double>& y) const {
  if (x_ref_.size() != x.size()) return true;
  const double lim2 = 0.25 * skin_ * skin_;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double dx = x[i] - x_ref_[i], dy = y[i] - y_ref_[i];
    if (dx * dx + dy * dy > lim2) return true;
  }
  return false;
}

bool NeighbourList::build(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r) {
  const std::size_t n = x.size();
  double r_max = 0, xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    r_max = std::max(r_max, r[i]);
    xmin = std::min(xmin, x[i]), xmax = std::max(xmax, x[i]);
    ymin = std::min(ymin, y[i]), ymax = std::max(ymax, y[i]);
  }
  if (!std::isfinite(xmin) || !std::isfinite(xmax) || !std::isfinite(ymin) || !std::isfinite(ymax) ||
      !std::isfinite(xmax - xmin) || !std::isfinite(ymax - ymin))
    return false;
  for (std::size_t i = 0; i < n; ++i)  // min/max skip NaN, so test each position too
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) return false;
  ++rebuilds_;
  // Cell size >= the largest cutoff, so all partners lie in the 3x3 block around a particle.
  // Cap the grid size: a few particles flung far away must not allocate a huge grid.
  double cell = 2 * r_max + skin_;
  // Sized in double: a blown-up but finite state can span more cells than a long holds.
  auto dim = [&](double lo, double hi) { return std::floor((hi - lo) / cell) + 1; };
  while (dim(xmin, xmax) * dim(ymin, ymax) > static_cast<double>(4 * n + 64)) cell *= 1.5;
  const long nx = static_cast<long>(dim(xmin, xmax)), ny = static_cast<long>(dim(ymin, ymax));
  const long cells = nx * ny;
  cell_start_.assign(static_cast<std::size_t>(cells + 1), 0);
  cell_of_.resize(n);
  const double inv = 1.0 / cell;
  for (std::size_t i = 0; i < n; ++i) {
    long cx = std::min(nx - 1, static_cast<long>((x[i] - xmin) * inv));
    long cy = std::min(ny - 1, static_cast<long>((y[i] - ymin) * inv));
    cell_of_[i] = static_cast<std::int32_t>(cy * nx + cx);
    ++cell_start_[static_cast<std::size_t>(cell_of_[i]) + 1];
  }
  for (long c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    std::vector<std::int32_t>& fill = new_start_;  // reuse as a cursor array
    fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_items_[static_cast<std::size_t>(fill[cell_of_[i]]++)] = static_cast<std::int32_t>(i);
  }

  new_start_.assign(n + 1, 0);
  new_j_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    new_start_[i] = static_cast<std::int32_t>(new_j_.size());
    long c = cell_of_[i], cx = c % nx, cy = c / nx;
    std::size_t row_begin = new_j_.size();
    for (long oy = std::max(0L, cy - 1); oy <= std::min(ny - 1, cy + 1); ++oy)
      for (long ox = std::max(0L, cx - 1); ox <= std::min(nx - 1, cx + 1); ++ox) {
        long cc = oy * nx + ox;
        for (std::int32_t k = cell_start_[cc]; k < cell_start_[cc + 1]; ++k) {
          std::int32_t j = cell_items_[static_cast<std::size_t>(k)];
          if (static_cast<std::size_t>(j) <= i) continue;
          double dx = x[i] - x[j], dy = y[i] - y[j], cut = r[i] + r[j] + skin_;
          if (dx * dx + dy * dy < cut * cut) new_j_.push_back(j);
        }
      }
    std::sort(new_j_.begin() + static_cast<long>(row_begin), new_j_.end());
  }
  new_start_[n] = static_cast<std::int32_t>(new_j_.size());

  if (keep_history_) {
    // Merge the old rows into the new ones: both are sorted by partner within a row.
    new_xi_.assign(new_j_.size(), 0.0);
    if (start_.size() == n + 1) {
      for (std::size_t i = 0; i < n; ++i) {
        std::int32_t a = start_[i], ae = start_[i + 1], b = new_start_[i], be = new_start_[i + 1];
        while (a < ae && b < be) {
          if (j_[a] == new_j_[b]) new_xi_[b++] = xi_[a++];
          else if (j_[a] < new_j_[b]) ++a;
          else ++b;
        }
      }
    }
    xi_.swap(new_xi_);
  }
  start_.swap(new_start_);
  j_.swap(new_j_);
  i_.resize(j_.size());
  for (std::size_t i = 0; i < n; ++i)
    std::fill(i_.begin() + start_[i], i_.begin() + start_[i + 1], static_cast<std::int32_t>(i));
  rs2_.resize(j_.size());
  for (std::size_t k = 0; k < j_.size(); ++k) {
    const double rs = r[static_cast<std::size_t>(i_[k])] + r[static_cast<std::size_t>(j_[k])];
    rs2_[k] = rs * rs;
  }
  x_ref_ = x;
  y_ref_ = y;
  return true;
}

void NeighbourList::renumber(const std::vector<std::int32_t>& where) {
  const std::size_t n = start_.empty() ? 0 : start_.size() - 1, m = j_.size();
  struct Entry {
    std::int32_t i, j;
    double xi, rs2;
  };
  std::vector<Entry> e(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::int32_t a = where[static_cast<std::size_t>(i_[k])], b = where[static_cast<std::size_t>(j_[k])];
    e[k] = {std::min(a, b), std::max(a, b), keep_history_ ? xi_[k] : 0.0, rs2_[k]};
  }
  std::sort(e.begin(), e.end(), [](const Entry& p, const Entry& q) { return p.i != q.i ? p.i < q.i : p.j < q.j; });
  std::fill(start_.begin(), start_.end(), 0);
  for (std::size_t k = 0; k < m; ++k) {
    i_[k] = e[k].i, j_[k] = e[k].j, rs2_[k] = e[k].rs2;
    if (keep_history_) xi_[k] = e[k].xi;
    ++start_[static_cast<std::size_t>(e[k].i) + 1];
  }
  for (std::size_t r = 0; r < n; ++r) start_[r + 1] += start_[r];
  auto permute = [&](std::vector<double>& v) {
    if (v.size() != where.size()) return;
    std::vector<double> out(v.size());
    for (std::size_t s = 0; s < v.size(); ++s) out[static_cast<std::size_t>(where[s])] = v[s];
    v.swap(out);
  };
  permute(x_ref_), permute(y_ref_);
}

std::size_t NeighbourList::bytes() const {
  auto cap = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return cap(start_) + cap(j_) + cap(i_) + cap(xi_) + cap(rs2_) + cap(x_ref_) + cap(y_ref_) + cap(cell_start_) + cap(cell_items_) +
         cap(cell_of_) + cap(new_start_) + cap(new_j_) + cap(new_xi_);
}

}  // namespace shaker::native
