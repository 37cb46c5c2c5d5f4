#pragma once
// The stability study's outputs from its verdict records (docs/stability.md): a table (rendered as
// Markdown, HTML and CSV) and a heat map (SVG written directly: rows = backend and axis, cells = the
// axis values in spec order, colour = class). Pure functions of the records, so `shaker stability`
// and the report draw the same map from stability.json.

#include <string>

#include <nlohmann/json.hpp>

#include "util/table.h"

namespace shaker::report {

/// records: array of {"case": StabilityCase::to_json(), "verdict": StabilityVerdict::to_json(), "wall_time_s": ...}
Table stability_table(const nlohmann::json& records);
std::string stability_csv(const nlohmann::json& records);
std::string stability_map_svg(const nlohmann::json& records);
/// Counts per class: {"stable": n, "refused": n, "stopped": n, "silently_wrong": n}.
nlohmann::json stability_counts(const nlohmann::json& records);
/// One sentence: how many cases of each class.
std::string stability_counts_text(const nlohmann::json& records);

}  // namespace shaker::report
