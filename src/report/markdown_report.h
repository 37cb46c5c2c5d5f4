#pragma once
// report.md: the report's tables in Markdown; figures are referenced by their CSV files.

#include <string>

#include "report/report_content.h"

namespace shaker::report {

std::string markdown_report(const ReportContent& rc);

}  // namespace shaker::report
