#pragma once
// The report's "Stability map" section: for each stability.json found among the inputs (a
// `shaker stability` output directory, docs/stability.md), the class counts, the heat map and the
// table of every case. Also writes the map as a standalone SVG and the table as CSV.

#include <string>
#include <vector>

#include "report/figure.h"
#include "results/result_set.h"
#include "util/table.h"

namespace shaker::report {

struct StabilityMap {
  std::vector<std::string> notes;  ///< paragraphs: source, counts, what the classes mean
  std::string svg;                 ///< the heat map (inline SVG)
  std::string svg_file;            ///< its standalone file name beside the report
  Table table;
};

/// One StabilityMap per stability.json in rs.stability_maps; appends the SVG and CSV files to `files`.
std::vector<StabilityMap> stability_section(const ResultSet& rs, std::vector<OutputFile>& files);

}  // namespace shaker::report
