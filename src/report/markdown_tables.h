#pragma once
// Markdown rendering of report tables and of the whole report.md.

#include <string>

#include "util/table.h"

namespace shaker::report {

/// A GitHub-style pipe table (cells escaped: '|' -> '\|', newlines -> spaces), caption in italics above.
std::string markdown_table(const Table& t);

}  // namespace shaker::report
