#include "native_backend/spatial_order.h"

#include <algorithm>
#include <cmath>

namespace shaker::native {

std::vector<std::int32_t> spatial_order(const std::vector<double>& x, const std::vector<double>& y, double cell) {
  const std::size_t n = x.size();
  std::vector<std::int32_t> order(n);
  if (n == 0) return order;
  const auto [xmin, xmax] = std::minmax_element(x.begin(), x.end());
  const auto [ymin, ymax] = std::minmax_element(y.begin(), y.end());
  // Capped like the neighbour grid: a few particles flung far away must not allocate a huge grid.
  auto dim = [&](double lo, double hi) { return std::floor((hi - lo) / cell) + 1; };
  while (dim(*xmin, *xmax) * dim(*ymin, *ymax) > static_cast<double>(4 * n + 64)) cell *= 1.5;
  const long nx = static_cast<long>(dim(*xmin, *xmax)), ny = static_cast<long>(dim(*ymin, *ymax));
  std::vector<std::int32_t> key(n), count(static_cast<std::size_t>(nx * ny) + 1, 0);
  const double inv = 1.0 / cell;
  for (std::size_t i = 0; i < n; ++i) {
    const long cx = std::min(nx - 1, static_cast<long>((x[i] - *xmin) * inv));
    const long cy = std::min(ny - 1, static_cast<long>((y[i] - *ymin) * inv));
    key[i] = static_cast<std::int32_t>(cx * ny + cy);
    ++count[static_cast<std::size_t>(key[i]) + 1];
  }
  for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  for (std::size_t i = 0; i < n; ++i) order[static_cast<std::size_t>(count[static_cast<std::size_t>(key[i])]++)] = static_cast<std::int32_t>(i);
  return order;
}

std::vector<std::int32_t> inverse_order(const std::vector<std::int32_t>& order) {
  std::vector<std::int32_t> where(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) where[static_cast<std::size_t>(order[k])] = static_cast<std::int32_t>(k);
  return where;
}

}  // namespace shaker::native
