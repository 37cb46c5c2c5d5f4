#pragma once
// The report's "Work-precision (bed level)" section (docs/work_precision.md, "Bed-level
// work-precision"): for the runs under a `work_precision` directory, each setting's error per bed
// observable against its backend's finest setting (and, for Box2D, against the native finest), with
// the seed-to-seed noise floor, against the wall time per simulated cycle. Plots, a table of every
// setting, the time to reach two ε per observable, a note on the default settings, and one CSV.

#include <string>
#include <vector>

#include "report/figure.h"
#include "report/gnuplot_svg.h"
#include "results/result_set.h"

namespace shaker::report {

struct WorkPrecisionSection {
  Figure figure;                   ///< id "work_precision": the panels, the CSV, the two tables
  std::vector<std::string> notes;  ///< paragraphs before the plots: what is compared, what is missing
  std::string defaults_note;       ///< after the tables: what they say about the default settings
};

/// Builds the section from rs.work_precision; appends work_precision_bed.csv to `files`.
WorkPrecisionSection work_precision_section(const ResultSet& rs, const Gnuplot& gp, std::vector<OutputFile>& files);

}  // namespace shaker::report
