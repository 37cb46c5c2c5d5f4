#pragma once
// A plain table (header + rows of text cells), built once and rendered both as Markdown
// (markdown_tables.h) and as HTML (html_report.h), so the two reports always show the same numbers.

#include <string>
#include <vector>

namespace shaker {

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

/// A small CSV builder; cells are quoted when they contain a comma, a quote or a newline.
class Csv {
 public:
  explicit Csv(const std::vector<std::string>& header) { row(header); }
  void row(const std::vector<std::string>& cells);
  const std::string& str() const { return text_; }

 private:
  std::string text_;
};

}  // namespace shaker
