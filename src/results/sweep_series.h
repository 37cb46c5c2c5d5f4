#pragma once
// Sweep families: within one configuration, the scene points that differ only in the swept
// parameter. A point's family is its spec with the swept parameter's fields removed (e.g. for the
// width: container.width, container.width_over_d and particles.count, which a width sweep at fixed
// depth changes together); a family with at least two distinct x values is a series (Figs. 2-3 and
// the trend claims). Points of other sweeps thus never enter a series they were not swept along.

#include <functional>
#include <string>
#include <vector>

#include "results/combined.h"
#include "results/result_set.h"

namespace shaker::report {

struct SeriesPoint {
  int point = -1;
  double x = kNaN;
  Combined y;
};

struct Series {
  int config = -1;
  std::string label;    ///< configuration label, plus the family's distinguishing fields if it has several
  std::string family;   ///< the distinguishing fields (may be empty)
  std::vector<SeriesPoint> points;  ///< by x
};

using PointNumber = std::function<double(int config, int point)>;
using PointReading = std::function<Combined(int config, int point)>;
/// A further split of the families (e.g. by aspect-ratio regime); its text joins the series label.
using PointGroup = std::function<std::string(int config, int point)>;

/// The series of every configuration along the parameter whose spec fields are `removed`. Points
/// with a non-finite x are left out.
std::vector<Series> sweep_series(const ResultSet& rs, const std::vector<std::string>& removed, const PointNumber& x,
                                 const PointReading& y, int min_distinct_x = 2, const PointGroup& split = nullptr);

/// The container geometry (width and depth fields together): width sweeps that scale the depth
/// with the width (fixed α, as experiments/fig2_width.json does) are one family.
std::vector<std::string> geometry_fields();

/// "α ≤ 0.2" or "α > 0.2" (the paper's two regimes of Fig. 2), "" when α is unknown.
std::string alpha_regime(const SceneFacts& f);

/// Spec fields of the sweeps the report knows.
const std::vector<std::string>& width_fields();      ///< container width (+ particle count)
const std::vector<std::string>& depth_fields();      ///< bed depth
const std::vector<std::string>& amplitude_fields();  ///< vibration amplitude
std::vector<std::string> amplitude_frequency_fields();
const std::vector<std::string>& wall_friction_fields();
const std::vector<std::string>& friction_fields();   ///< particle-wall and particle-particle friction
const std::vector<std::string>& restitution_fields();
const std::vector<std::string>& wall_tilt_fields();  ///< the side walls' lean

}  // namespace shaker::report
