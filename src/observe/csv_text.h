#pragma once
// A small CSV text builder for the observers' files (numbers with 10 significant digits, NaN empty).

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

namespace shaker {

class CsvText {
 public:
  explicit CsvText(std::initializer_list<const char*> header) {
    bool first = true;
    for (const char* h : header) text_ += (first ? "" : ","), text_ += h, first = false;
    text_ += '\n';
  }
  void row(std::initializer_list<double> values) {
    bool first = true;
    char buf[32];
    for (double v : values) {
      if (!first) text_ += ',';
      first = false;
      if (!std::isfinite(v)) continue;
      if (v == std::floor(v) && std::abs(v) < 1e15) std::snprintf(buf, sizeof buf, "%.0f", v);
      else std::snprintf(buf, sizeof buf, "%.10g", v);
      text_ += buf;
    }
    text_ += '\n';
  }
  const std::string& str() const { return text_; }

 private:
  std::string text_;
};

}  // namespace shaker
