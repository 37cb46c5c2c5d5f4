#include "native_backend/neighbour_list.h"

#include <algorithm>
#include <cmath>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif
#ifdef _OPENMP
#include <omp.h>
#endif

namespace shaker::native {

namespace {
int team_size() {
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}
int team_rank() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}
}  // namespace

bool NeighbourList::bin(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r) {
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
  // Cell size >= the largest cutoff, so all partners lie in the 3x3 block around a particle.
  // Cap the grid size: a few particles flung far away must not allocate a huge grid.
  double cell = 2 * r_max + skin_;
  // Sized in double: a blown-up but finite state can span more cells than a long holds.
  auto dim = [&](double lo, double hi) { return std::floor((hi - lo) / cell) + 1; };
  while (dim(xmin, xmax) * dim(ymin, ymax) > static_cast<double>(4 * n + 64)) cell *= 1.5;
  nx_ = static_cast<long>(dim(xmin, xmax)), ny_ = static_cast<long>(dim(ymin, ymax));
  const long cells = nx_ * ny_;
  cell_start_.assign(static_cast<std::size_t>(cells + 1), 0);
  cell_of_.resize(n);
  const double inv = 1.0 / cell;
  for (std::size_t i = 0; i < n; ++i) {
    long cx = std::min(nx_ - 1, static_cast<long>((x[i] - xmin) * inv));
    long cy = std::min(ny_ - 1, static_cast<long>((y[i] - ymin) * inv));
    cell_of_[i] = static_cast<std::int32_t>(cy * nx_ + cx);
    ++cell_start_[static_cast<std::size_t>(cell_of_[i]) + 1];
  }
  for (long c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  cell_x_.resize(n), cell_y_.resize(n), cell_r_.resize(n);
  std::vector<std::int32_t>& fill = new_start_;  // reuse as a cursor array
  fill.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(fill[cell_of_[i]]++);
    cell_items_[k] = static_cast<std::int32_t>(i);
    cell_x_[k] = x[i], cell_y_[k] = y[i], cell_r_[k] = r[i];  // in cell order: the scan reads them in sequence
  }
  new_start_.assign(n + 1, 0);
  return true;
}

void NeighbourList::scan_rows(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r,
                              std::size_t i0, std::size_t i1, std::vector<std::int32_t>& rows) {
  // Each row scans three spans of the cell order (the three cells of a grid row are adjacent in
  // it), branch-free: every candidate is written and the count advances only for a listed one.
  // new_start_[i] gets the row's offset in `rows`.
  const long nx = nx_, ny = ny_;
  std::size_t count = 0;
  const std::int32_t* __restrict items = cell_items_.data();
  const std::int32_t* __restrict cstart = cell_start_.data();
  const double* __restrict cxs = cell_x_.data();
  const double* __restrict cys = cell_y_.data();
  const double* __restrict crs = cell_r_.data();
  const double skin = skin_;
  for (std::size_t i = i0; i < i1; ++i) {
    new_start_[i] = static_cast<std::int32_t>(count);
    const long c = cell_of_[i], cx = c % nx, cy = c / nx;
    const long x0 = std::max(0L, cx - 1), x1 = std::min(nx - 1, cx + 1);
    const long y0 = std::max(0L, cy - 1), y1 = std::min(ny - 1, cy + 1);
    std::size_t candidates = 0;
    for (long oy = y0; oy <= y1; ++oy)
      candidates += static_cast<std::size_t>(cstart[oy * nx + x1 + 1] - cstart[oy * nx + x0]);
    if (rows.size() < count + candidates + 8) rows.resize(2 * (count + candidates + 8));  // + 8: a vector store's lanes
    std::int32_t* __restrict out = rows.data();
    const double xi = x[i], yi = y[i], ri = r[i];
    const auto self = static_cast<std::int32_t>(i);
    for (long oy = y0; oy <= y1; ++oy) {
      const std::int32_t k1 = cstart[oy * nx + x1 + 1];
      std::int32_t k = cstart[oy * nx + x0];
#if defined(__AVX512F__) && defined(__AVX512VL__)
      // Eight candidates per instruction (masked loads for the span's tail, a register compress
      // of the listed ones); the same comparisons as the scalar loop, so the same list.
      for (; k < k1; k += 8) {
        const __mmask8 live = k1 - k >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << (k1 - k)) - 1);
        const __m512d dx = _mm512_sub_pd(_mm512_set1_pd(xi), _mm512_maskz_loadu_pd(live, cxs + k));
        const __m512d dy = _mm512_sub_pd(_mm512_set1_pd(yi), _mm512_maskz_loadu_pd(live, cys + k));
        const __m512d cut = _mm512_add_pd(_mm512_add_pd(_mm512_set1_pd(ri), _mm512_maskz_loadu_pd(live, crs + k)),
                                          _mm512_set1_pd(skin));
        const __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
        const __m256i j = _mm256_maskz_loadu_epi32(live, items + k);
        const __mmask8 listed = _mm512_mask_cmp_pd_mask(live, d2, _mm512_mul_pd(cut, cut), _CMP_LT_OQ) &
                                _mm256_mask_cmpgt_epi32_mask(live, j, _mm256_set1_epi32(self));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + count), _mm256_maskz_compress_epi32(listed, j));
        count += static_cast<std::size_t>(__builtin_popcount(listed));
      }
#endif
      for (; k < k1; ++k) {
        const double dx = xi - cxs[k], dy = yi - cys[k], cut = ri + crs[k] + skin;  // as (r_i + r_j) + skin
        const std::int32_t j = items[k];
        out[count] = j;
        count += static_cast<std::size_t>((j > self) & (dx * dx + dy * dy < cut * cut));
      }
    }
    // Rows are short (a few partners): insertion sort by partner.
    for (std::size_t a = static_cast<std::size_t>(new_start_[i]) + 1; a < count; ++a) {
      const std::int32_t v = out[a];
      std::size_t b = a;
      for (; b > static_cast<std::size_t>(new_start_[i]) && out[b - 1] > v; --b) out[b] = out[b - 1];
      out[b] = v;
    }
  }
  rows.resize(count);
}

void NeighbourList::place_rows(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r,
                               std::size_t i0, std::size_t i1, const std::vector<std::int32_t>& rows, std::size_t offset) {
  const std::size_t n = x.size();
  std::copy(rows.begin(), rows.end(), new_j_.begin() + static_cast<long>(offset));
  for (std::size_t i = i0; i < i1; ++i) new_start_[i] += static_cast<std::int32_t>(offset);
  const auto row_end = [&](std::size_t i) { return i + 1 < i1 ? new_start_[i + 1] : static_cast<std::int32_t>(offset + rows.size()); };
  if (keep_history_) {
    // Merge the old rows into the new ones: both are sorted by partner within a row.
    const bool old_rows = start_.size() == n + 1;
    for (std::size_t i = i0; i < i1; ++i) {
      std::int32_t b = new_start_[i];
      const std::int32_t be = row_end(i);
      std::fill(new_xi_.begin() + b, new_xi_.begin() + be, 0.0);
      if (!old_rows) continue;
      std::int32_t a = start_[i];
      const std::int32_t ae = start_[i + 1];
      while (a < ae && b < be) {
        if (j_[a] == new_j_[b]) new_xi_[b++] = xi_[a++];
        else if (j_[a] < new_j_[b]) ++a;
        else ++b;
      }
    }
  }
  // The old owner and radius-sum arrays are not read by the merge: written in place.
  for (std::size_t i = i0; i < i1; ++i)
    for (std::int32_t k = new_start_[i], e = row_end(i); k < e; ++k) {
      i_[static_cast<std::size_t>(k)] = static_cast<std::int32_t>(i);
      const double rs = r[i] + r[static_cast<std::size_t>(new_j_[static_cast<std::size_t>(k)])];
      rs2_[static_cast<std::size_t>(k)] = rs * rs;
    }
  std::copy(x.begin() + static_cast<long>(i0), x.begin() + static_cast<long>(i1), x_ref_.begin() + static_cast<long>(i0));
  std::copy(y.begin() + static_cast<long>(i0), y.begin() + static_cast<long>(i1), y_ref_.begin() + static_cast<long>(i0));
}

bool NeighbourList::build(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r) {
  // Every thread of an enclosing parallel region calls this (or one thread, outside any): the
  // binning is serial, the rows are scanned and placed in thread-order blocks of particles, so
  // the list is the same for every thread count.
  const int nt = team_size(), t = team_rank();
  const std::size_t n = x.size();
#pragma omp single
  {
    binned_ = bin(x, y, r);
    if (binned_) ++rebuilds_;
    if (parts_.size() < static_cast<std::size_t>(nt)) parts_.resize(static_cast<std::size_t>(nt));
  }  // an implicit barrier
  if (!binned_) return false;
  const std::size_t i0 = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
  const std::size_t i1 = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt);
  std::vector<std::int32_t>& rows = parts_[static_cast<std::size_t>(t)];
  scan_rows(x, y, r, i0, i1, rows);
#pragma omp barrier
  std::size_t offset = 0;
  for (int u = 0; u < t; ++u) offset += parts_[static_cast<std::size_t>(u)].size();
#pragma omp single
  {
    std::size_t total = 0;
    for (int u = 0; u < nt; ++u) total += parts_[static_cast<std::size_t>(u)].size();
    new_j_.resize(total);
    new_start_[n] = static_cast<std::int32_t>(total);
    if (keep_history_) new_xi_.resize(total);
    i_.resize(total), rs2_.resize(total);
    x_ref_.resize(n), y_ref_.resize(n);
  }  // an implicit barrier
  place_rows(x, y, r, i0, i1, rows, offset);
#pragma omp barrier
#pragma omp single
  {
    if (keep_history_) xi_.swap(new_xi_);
    start_.swap(new_start_);
    j_.swap(new_j_);
  }  // an implicit barrier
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
  std::size_t parts = 0;
  for (const auto& v : parts_) parts += cap(v);
  return parts + cap(start_) + cap(j_) + cap(i_) + cap(xi_) + cap(rs2_) + cap(x_ref_) + cap(y_ref_) + cap(cell_start_) + cap(cell_items_) +
         cap(cell_of_) + cap(cell_x_) + cap(cell_y_) + cap(cell_r_) + cap(new_start_) + cap(new_j_) + cap(new_xi_);
}

}  // namespace shaker::native
