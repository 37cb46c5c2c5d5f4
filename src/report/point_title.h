#pragma once
// A scene point's name for people: "Table 1 (W/d 50, H/d 20, a/d 1, 20 Hz)", or its geometry and
// drive with what sets it apart ("W/d 100, H/d 20, a/d 1, 20 Hz, μ_pw 0.5"), then its short name
// (P17) for the tables that list every point.

#include <string>

#include "results/result_set.h"

namespace shaker::report {

std::string point_title(const ScenePoint& point);

}  // namespace shaker::report
