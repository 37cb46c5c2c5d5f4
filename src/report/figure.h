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
  std::vector<std::string> findings;  ///< sentences for the report's findings, from this figure's data
};

struct OutputFile {
  std::string name, content;
};

/// A colour per configuration index, the same in every plot (Okabe-Ito: colour-blind safe), and a
/// gnuplot point type and dash type, so that configurations whose colours repeat still differ.
std::string config_colour(int config);
int config_point_type(int config);
int config_dash(int config);

/// Plots drawn per figure at most (points beyond it are in the CSV files only).
inline constexpr int kMaxPlottedPoints = 6;

}  // namespace shaker::report
