#pragma once
// Spatial order of the particle arrays. Particles are spawned row by row, but a shaken bed mixes:
// after a few hundred cycles the partners of particle i sit anywhere in memory, every pair gathers
// from a cold line, and two threads that own blocks of rows read and write each other's lines
// every step. Re-sorting the arrays by grid cell (column-major: a wide bed splits into vertical
// strips) keeps neighbours near in memory. The backend keeps each slot's spawn id, so observers
// and failure messages still see spawn order.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace shaker::native {

/// The slots in spatial order: order[new slot] = old slot. Cells of side `cell` (m), columns of
/// cells left to right, bottom to top within a column, slot order within a cell (stable: the same
/// state gives the same order).
std::vector<std::int32_t> spatial_order(const std::vector<double>& x, const std::vector<double>& y, double cell);

/// where[old slot] = new slot.
std::vector<std::int32_t> inverse_order(const std::vector<std::int32_t>& order);

/// v[new] = v[order[new]], in place: v keeps its buffer (the step holds pointers into it).
template <typename T>
void apply_order(std::vector<T>& v, const std::vector<std::int32_t>& order, std::vector<T>& scratch) {
  if (v.empty()) return;
  scratch.resize(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = v[static_cast<std::size_t>(order[k])];
  std::copy(scratch.begin(), scratch.end(), v.begin());
}

}  // namespace shaker::native
