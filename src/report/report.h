#pragma once
// `shaker report DIR... --out REPORT`: merges finished runs into report.html, report.md and one CSV
// per figure and table (docs/report.md). Everything is written atomically.

#include <filesystem>
#include <string>
#include <vector>

namespace shaker::report {

struct ReportSummary {
  std::size_t runs = 0, skipped = 0, configurations = 0, points = 0;
  std::size_t work_precision_runs = 0, stability_maps = 0;
  bool plots = false;
  std::vector<std::string> files;
};

/// Throws SpecError for a missing input or when no result.json is found at all.
ReportSummary write_report(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out);

}  // namespace shaker::report
