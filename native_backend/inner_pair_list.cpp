#include "native_backend/inner_pair_list.h"

#include <algorithm>
#include <cmath>

#include "native_backend/force_pass.h"

namespace shaker::native {

void InnerPairList::sync_to(NeighbourList& nl) const {
  if (!built_ || built_for_ != nl.rebuilds() || xi_.empty()) return;
  std::vector<double>& xi = nl.history();
  for (std::size_t m = 0; m < k_.size(); ++m) xi[static_cast<std::size_t>(k_[m])] = xi_[m];
}

void InnerPairList::release(NeighbourList& nl) {
  sync_to(nl);
  forget();
}

void InnerPairList::make(NeighbourList& nl, const ParticleArrays& p) {
  sync_to(nl);
  const std::size_t n = p.size(), m = nl.pair_count();
  const std::vector<double>& rs2 = nl.touch_distance2();
  std::vector<double>& xi = nl.history();
  const bool history = !xi.empty();
  // The cut (r_i + r_j + skin)^2 of each entry, made again for each list.
  if (cut_for_ != nl.rebuilds() || cut2_.size() != m) {
    cut2_.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
      const double cut = std::sqrt(rs2[k]) + skin_;
      cut2_[k] = cut * cut;
    }
    cut_for_ = nl.rebuilds();
  }
  // The touch test with the cut for a radius sum keeps the entries in order and drops the spring
  // of every other one (not touching now), as the force pass's test would.
  k_.resize(m + 8), i_.resize(m + 8), j_.resize(m + 8), dx_.resize(m + 8), dy_.resize(m + 8);
  const auto test = [&]<bool kHistory>(double* springs) {
    return touching_entries<kHistory>(p.x.data(), p.y.data(), cut2_.data(), nl.owner().data(), nl.partner().data(), springs,
                                      0, static_cast<std::int32_t>(m), k_.data(), i_.data(), j_.data(), dx_.data(), dy_.data());
  };
  const std::size_t kept = history ? test.template operator()<true>(xi.data()) : test.template operator()<false>(nullptr);
  k_.resize(kept), i_.resize(kept), j_.resize(kept);
  rs2_.resize(kept);
  xi_.resize(history ? kept : 0);
  for (std::size_t e = 0; e < kept; ++e) {
    const auto k = static_cast<std::size_t>(k_[e]);
    rs2_[e] = rs2[k];
    if (history) xi_[e] = xi[k];
  }
  start_.assign(n + 1, 0);
  for (std::size_t e = 0; e < kept; ++e) ++start_[static_cast<std::size_t>(i_[e]) + 1];
  for (std::size_t i = 0; i < n; ++i) start_[i + 1] += start_[i];
  x_ref_.assign(p.x.begin(), p.x.end());
  y_ref_.assign(p.y.begin(), p.y.end());
  const double* xr = nl.x_ref();
  const double* yr = nl.y_ref();
  double offset2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x_ref_[i] - xr[i], dy = y_ref_[i] - yr[i];
    offset2 = std::max(offset2, dx * dx + dy * dy);
  }
  max_offset2_ = std::isfinite(offset2) ? offset2 : INFINITY;
  built_ = true, moved_ = false;
  built_for_ = nl.rebuilds();
  ++remakes_;
}

std::size_t InnerPairList::bytes() const {
  auto cap = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return cap(start_) + cap(j_) + cap(i_) + cap(k_) + cap(rs2_) + cap(xi_) + cap(x_ref_) + cap(y_ref_) + cap(cut2_) +
         cap(dx_) + cap(dy_);
}

}  // namespace shaker::native
