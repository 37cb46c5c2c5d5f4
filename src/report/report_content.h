#pragma once
// The report's content, computed once from the runs and rendered twice (report.md, report.html):
// inputs, configurations and scene points, the contact-model headline table, the claims and
// Figs. 1-4, then the bed-level work-precision section. Also collects the CSV files.

#include <string>
#include <vector>

#include "study/claims/claims.h"
#include "report/figure.h"
#include "report/gnuplot_svg.h"
#include "results/result_set.h"
#include "util/table.h"
#include "report/stability_section.h"
#include "report/verdict_matrix.h"
#include "report/work_precision_section.h"

namespace shaker::report {

struct ReportContent {
  std::vector<std::string> findings;  ///< the first screen: sentences written from the data
  VerdictMatrix verdicts;             ///< the first screen: claims x configurations
  std::string lede;                   ///< one line under the title: what the report covers
  std::vector<std::string> summary;  ///< paragraphs (Markdown inline: **bold**, `code`)
  std::string plots_note;
  bool plots_drawn = false;
  Table answer;             ///< the first table: wall-band flow beside the side-wall drag
  std::string answer_note;
  Table inputs, skipped, configurations, points;
  std::vector<Table> contact_model;
  std::string contact_model_note;
  std::string claims_note;  ///< "claims not defined", or where they were read from
  bool claims_defined = false;
  Table claims;
  std::vector<Figure> figures;
  WorkPrecisionSection work_precision;  ///< after the figures
  std::vector<StabilityMap> stability;  ///< after work-precision (one per stability map among the inputs)
  std::vector<std::string> data_files;  ///< CSV files written beside the report
};

/// Builds the content; appends every CSV to `files`.
ReportContent build_content(const ResultSet& rs, const ClaimVerdicts& claims, const Gnuplot& gp,
                            std::vector<OutputFile>& files);

}  // namespace shaker::report
