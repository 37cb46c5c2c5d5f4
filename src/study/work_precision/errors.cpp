#include "study/work_precision/errors.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "results/point_values.h"

namespace shaker::report {

using nlohmann::json;

const std::vector<BedObsInfo>& bed_observables() {
  // ε: profiles and drag in bed weights, phases in degrees, the cell in grain diameters, J relative.
  static const std::vector<BedObsInfo> obs = {
      {BedObs::FloorProfile, "floor_profile", "floor force profile", "fraction of Mg", "% of Mg", 100, {0.05, 0.02}},
      {BedObs::WallProfile, "wall_profile", "side-wall tangential profile", "fraction of Mg", "% of Mg", 100, {0.05, 0.02}},
      {BedObs::KeProfile, "ke_profile", "KE profile", "fraction of reference RMS", "% of ref. RMS", 100, {0.10, 0.05}},
      {BedObs::Takeoff, "takeoff_phase", "take-off phase", "deg", "deg", 1, {2.0, 0.5}},
      {BedObs::Landing, "landing_phase", "landing phase", "deg", "deg", 1, {2.0, 0.5}},
      {BedObs::NetDrag, "net_drag", "net side-wall drag", "fraction of Mg", "% of Mg", 100, {0.01, 0.005}},
      {BedObs::W, "w_over_d", "w/d", "d", "d", 1, {1.0, 0.5}},
      {BedObs::H, "h_over_d", "h/d", "d", "d", 1, {1.0, 0.5}},
      {BedObs::J, "J_per_cycle", "J", "fraction of reference J", "% of ref. J", 100, {0.20, 0.10}},
  };
  return obs;
}

namespace {

BedError undefined(const std::string& why) { return {kNaN, why}; }

/// The bed weight Mg of a record (wall_shear, else momentum_closure), NaN when absent.
double bed_weight(const json& r) {
  for (const char* b : {"wall_shear", "momentum_closure"})
    if (const json* blk = block_of(r, b)) {
      const double w = number_at(*blk, "/bed_weight_N");
      if (w > 0) return w;
    }
  return kNaN;
}

std::optional<std::vector<double>> numbers(const json& block, const std::string& ptr) {
  const json::json_pointer p(ptr);
  if (!block.contains(p) || !block[p].is_array()) return std::nullopt;
  std::vector<double> v;
  for (const auto& x : block[p]) {
    if (!x.is_number() || !std::isfinite(x.get<double>())) return std::nullopt;
    v.push_back(x.get<double>());
  }
  return v;
}

/// `v` sampled at the ascending phases `p` (one period, degrees), linearly interpolated at `q` with
/// wrap-around.
double periodic_at(const std::vector<double>& p, const std::vector<double>& v, double q) {
  const std::size_t n = p.size();
  std::size_t hi = static_cast<std::size_t>(std::upper_bound(p.begin(), p.end(), q) - p.begin());
  const std::size_t lo_i = hi == 0 ? n - 1 : hi - 1, hi_i = hi == n ? 0 : hi;
  const double x0 = hi == 0 ? p[lo_i] - 360 : p[lo_i], x1 = hi == n ? p[hi_i] + 360 : p[hi_i];
  return x1 > x0 ? v[lo_i] + (v[hi_i] - v[lo_i]) * (q - x0) / (x1 - x0) : v[lo_i];
}

/// The profile at `values` of `block`, divided by `scale`, against the reference's: the RMS of the
/// difference (and the RMS of the reference, for relative measures). bed_state frames fall on whole
/// steps (phase off by up to one step, 1.44° at 250 steps per cycle), so phases that differ by less
/// than half a bin are matched by interpolating the run's profile at the reference's phases.
BedError profile_rms(const json& run, const json& ref, const std::string& block, const std::string& values,
                     double scale_run, double scale_ref, bool relative) {
  const json* a = block_of(run, block);
  const json* b = block_of(ref, block);
  if (!a || !b) return undefined(std::string("no ") + block + " block" + (a ? " in the reference" : ""));
  auto va = numbers(*a, values), vb = numbers(*b, values), pa = numbers(*a, "/phase_deg"), pb = numbers(*b, "/phase_deg");
  if (!va || !vb || va->empty()) return undefined(block + values + " missing or not finite");
  if (!pa || !pb || pa->size() != pb->size() || va->size() != pa->size() || vb->size() != pb->size())
    return undefined(block + ": phase bins missing or of different sizes");
  const double half_bin = 180.0 / static_cast<double>(pa->size());
  bool same = true;
  for (std::size_t k = 0; k < pa->size(); ++k) {
    const double d = std::abs((*pa)[k] - (*pb)[k]);
    if (d >= half_bin || (k && (*pa)[k] <= (*pa)[k - 1])) return undefined(block + ": the phase bins differ");
    same = same && d <= 1e-6;
  }
  if (!same) {
    std::vector<double> at_ref;
    for (double q : *pb) at_ref.push_back(periodic_at(*pa, *va, q));
    va = std::move(at_ref);
  }
  if (!(scale_run > 0) || !(scale_ref > 0)) return undefined("no bed weight");
  double d2 = 0, r2 = 0;
  for (std::size_t k = 0; k < va->size(); ++k) {
    const double x = (*va)[k] / scale_run, y = (*vb)[k] / scale_ref;
    d2 += (x - y) * (x - y);
    r2 += y * y;
  }
  const double n = static_cast<double>(va->size());
  const double rms = std::sqrt(d2 / n), ref_rms = std::sqrt(r2 / n);
  if (!relative) return {rms, ""};
  if (!(ref_rms > 0)) return undefined("the reference profile is zero");
  return {rms / ref_rms, ""};
}

double value_in(const json& r, const std::string& block, const std::string& ptr) {
  const json* b = block_of(r, block);
  return b ? number_at(*b, ptr) : kNaN;
}

BedError phase_error(const json& run, const json& ref, const std::string& key) {
  const double a = value_in(run, "bed_state", "/" + key), b = value_in(ref, "bed_state", "/" + key);
  if (!std::isfinite(a) || !std::isfinite(b)) return undefined("bed_state." + key + " undefined (no flight?)");
  const double d = std::fmod(std::abs(a - b), 360.0);
  return {std::min(d, 360.0 - d), ""};  // phases on the circle: 359° and 1° are 2° apart
}

/// Mean over the walls with a convection cell (direction down or up) of `key`; NaN without one.
double cell_mean(const json& r, const std::string& key) {
  const json* c = block_of(r, "convection");
  if (!c) return kNaN;
  double sum = 0;
  int n = 0;
  for (const char* wall : {"left", "right"}) {
    if (!c->contains(wall) || !(*c)[wall].is_object()) continue;
    const json& w = (*c)[wall];
    const std::string dir = w.contains("direction") && w["direction"].is_string() ? w["direction"].get<std::string>() : "";
    const double v = number_at(w, "/" + key);
    if ((dir == "down" || dir == "up") && std::isfinite(v)) sum += v, ++n;
  }
  return n ? sum / n : kNaN;
}

BedError cell_error(const json& run, const json& ref, const std::string& key) {
  const double a = cell_mean(run, key), b = cell_mean(ref, key);
  if (!std::isfinite(a) || !std::isfinite(b)) return undefined(std::string("no convection cell") + (std::isfinite(a) ? " in the reference" : ""));
  return {std::abs(a - b), ""};
}

double total_J(const json& r) {
  const double l = value_in(r, "convection", "/left/J_per_cycle"), rt = value_in(r, "convection", "/right/J_per_cycle");
  return std::isfinite(l) && std::isfinite(rt) ? l + rt : kNaN;
}

}  // namespace

BedErrors bed_errors(const json& run, const json& ref) {
  BedErrors e;
  const double mg = bed_weight(run), mg_ref = bed_weight(ref);
  auto at = [&](BedObs o) -> BedError& { return e[static_cast<std::size_t>(o)]; };
  at(BedObs::FloorProfile) = profile_rms(run, ref, "wall_shear", "/floor_N", mg, mg_ref, false);
  at(BedObs::WallProfile) = profile_rms(run, ref, "wall_shear", "/tangential_N", mg, mg_ref, false);
  at(BedObs::KeProfile) = profile_rms(run, ref, "bed_state", "/profile/ke_J", 1, 1, true);
  at(BedObs::Takeoff) = phase_error(run, ref, "takeoff_phase_deg");
  at(BedObs::Landing) = phase_error(run, ref, "landing_phase_deg");
  const double net = value_in(run, "wall_shear", "/net_tangential_N"), net_ref = value_in(ref, "wall_shear", "/net_tangential_N");
  at(BedObs::NetDrag) = std::isfinite(net) && std::isfinite(net_ref) && mg > 0 && mg_ref > 0
                            ? BedError{std::abs(net / mg - net_ref / mg_ref), ""}
                            : undefined("wall_shear.net_tangential_N or the bed weight undefined");
  at(BedObs::W) = cell_error(run, ref, "w_over_d");
  at(BedObs::H) = cell_error(run, ref, "h_over_d");
  const double J = total_J(run), J_ref = total_J(ref);
  if (!std::isfinite(J) || !std::isfinite(J_ref)) at(BedObs::J) = undefined("convection J_per_cycle undefined");
  else if (J_ref == 0) at(BedObs::J) = undefined("the reference J is 0");
  else at(BedObs::J) = {std::abs(J - J_ref) / std::abs(J_ref), ""};
  return e;
}

}  // namespace shaker::report
