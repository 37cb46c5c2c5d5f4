#pragma once
// What a figure section of the report consists of: plot panels (inline SVG, or the reason they were
// skipped), the CSV files holding its data, and a line saying why it is empty when it is.

#include <string>
#include <vector>

#include "util/table.h"

namespace shaker::report {

struct Panel {
  std::string title;
  std::string svg;      ///< inline SVG; empty when the plot was skipped
  std::string skipped;  ///< why there is no SVG
};

struct Figure {
  std::string id;            ///< "fig1", ...
  std::string title, caption;
  std::string empty_reason;  ///< non-empty: the figure has no data ("no runs for this figure")
  std::vector<Panel> panels;
  std::vector<std::string> csv_files;
  std::vector<Table> tables;
};

struct OutputFile {
  std::string name, content;
};

/// A colour per configuration index, the same in every plot.
std::string config_colour(int config);

/// Plots drawn per figure at most (points beyond it are in the CSV files only).
inline constexpr int kMaxPlottedPoints = 6;

}  // namespace shaker::report
