#pragma once
// report.html: one self-contained page (inline CSS and SVG, no scripts, no external references),
// readable offline.

#include <string>

#include "report/report_content.h"
#include "util/table.h"

namespace shaker::report {

std::string html_report(const ReportContent& rc);

/// HTML-escapes `s` and renders its Markdown inline marks (**bold**, `code`).
std::string html_inline(const std::string& s);
std::string html_table(const Table& t);

}  // namespace shaker::report
