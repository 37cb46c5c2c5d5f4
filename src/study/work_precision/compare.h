#pragma once
// The three comparisons of the bed-level work-precision section: the reference backend (native)
// against its finest setting, the rigid backend (Box2D) against its own finest (self-convergence)
// and against the reference's finest (model gap),
// each with its noise floor, and the "time to reach ε" along a steps ladder.

#include <array>
#include <string>
#include <vector>

#include "study/work_precision/errors.h"
#include "study/work_precision/runs.h"

namespace shaker::report {

using NoiseFloor = std::array<double, kBedObsCount>;

struct WpComparison {
  std::string id, label;      ///< "native" / "box2d_self" / "box2d_gap"; table label
  std::string backend;        ///< whose runs are compared
  bool rigid = false;         ///< the rigid backend's runs (WpSet::rigid), else the reference backend's
  bool model_gap = false;     ///< against the reference backend's finest, not the runs' own
  int reference = -1;         ///< index into WpSet::runs; -1 when missing
  std::string reference_label;
  NoiseFloor noise{};         ///< per observable; NaN when unknown
  std::string noise_source;   ///< how the noise floor was obtained, or why it is unknown
  std::vector<int> rows;      ///< compared runs: the ladder coarse to fine, then the other knobs
  std::vector<BedErrors> errors;  ///< one per row
  std::vector<int> ladder;    ///< the rows on the steps ladder at the reference's seed (time-to-ε candidates)
  std::string missing;        ///< non-empty: the comparison cannot be made, and why
};

/// native, box2d_self, box2d_gap (always three; `missing` says when one cannot be made).
std::vector<WpComparison> wp_comparisons(const WpSet& set);

/// The shown error: "≤ noise (x)" at or below a known noise floor x, else the number; "n/a" undefined.
std::string error_cell(double error, double noise, const BedObsInfo& o);
bool within_noise(double error, double noise);

/// "the cheapest ladder setting whose error ≤ ε, with its s/cycle", "not reached", or "below noise
/// floor resolution" when ε is below the noise floor. Cheapest = fewest steps per cycle.
std::string time_to_eps(const WpSet& set, const WpComparison& c, std::size_t obs, double eps);

/// A run's knob value as text: "t_c/10", "2000 steps/cycle", "4/2".
std::string setting_value(const WpRun& w);
/// A run's setting as text: "native t_c/100 (seed 1)".
std::string setting_label(const WpRun& w);

}  // namespace shaker::report
