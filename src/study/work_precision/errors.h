#pragma once
// The bed-level error measures of the work-precision section (docs/work_precision.md,
// "Bed-level work-precision"): how far one run's phase profiles and scalars lie from a reference
// run's. The measures and the two ε of each were fixed before any work-precision data existed.

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/combined.h"

namespace shaker::report {

enum class BedObs { FloorProfile, WallProfile, KeProfile, Takeoff, Landing, NetDrag, W, H, J };
inline constexpr std::size_t kBedObsCount = 9;

struct BedObsInfo {
  BedObs id;
  std::string key;              ///< CSV id, e.g. "floor_profile"
  std::string label;            ///< table and plot label
  std::string unit;             ///< unit of the error itself (CSV), e.g. "fraction of Mg"
  std::string shown_unit;       ///< unit as shown in tables and plots, e.g. "% of Mg"
  double shown_scale;           ///< shown = error × shown_scale (100 for fractions shown in %)
  std::array<double, 2> eps;    ///< the two ε of the time-to-ε table (loose, tight), in `unit`
};

/// The nine observables, in table order.
const std::vector<BedObsInfo>& bed_observables();

struct BedError {
  double value = kNaN;
  std::string why;  ///< why it is undefined
  bool defined() const { return value == value; }
};
using BedErrors = std::array<BedError, kBedObsCount>;

/// The error of every observable of `run` against `ref` (two result.json records):
///   floor / side-wall force profile: RMS over the bins of (F/Mg − F_ref/Mg_ref), each run in its own
///     bed weights (seeds differ in mass by a fraction of a percent);
///   KE profile: RMS(ke − ke_ref) / RMS(ke_ref);
///   take-off, landing phase: |Δ| on the circle [deg];
///   net side-wall drag: |net/Mg − net_ref/Mg_ref|;
///   w, h: |Δ| of the mean over the walls with a cell (direction down or up) [d];
///   J: |ΔJ| / |J_ref|, J = left + right J per cycle.
/// Undefined (with `why`) when a block, a value or matching phase bins are missing.
BedErrors bed_errors(const nlohmann::json& run, const nlohmann::json& ref);

}  // namespace shaker::report
