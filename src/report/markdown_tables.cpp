#include "report/markdown_tables.h"

namespace shaker::report {

namespace {

std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out.empty() ? " " : out;
}

}  // namespace

std::string markdown_table(const Table& t) {
  std::string out;
  if (!t.caption.empty()) out += "*" + cell(t.caption) + "*\n\n";
  if (t.header.empty()) return out;
  out += "|";
  for (const auto& h : t.header) out += " " + cell(h) + " |";
  out += "\n|";
  for (std::size_t i = 0; i < t.header.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& r : t.rows) {
    out += "|";
    for (std::size_t i = 0; i < t.header.size(); ++i) out += " " + cell(i < r.size() ? r[i] : "") + " |";
    out += "\n";
  }
  return out + "\n";
}

}  // namespace shaker::report
