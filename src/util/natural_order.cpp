#include "util/natural_order.h"

#include <cctype>
#include <cstdlib>

namespace shaker {

bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      char* ea = nullptr;
      char* eb = nullptr;
      const double x = std::strtod(a.c_str() + i, &ea), y = std::strtod(b.c_str() + j, &eb);
      if (x != y) return x < y;
      i = static_cast<std::size_t>(ea - a.c_str()), j = static_cast<std::size_t>(eb - b.c_str());
      continue;
    }
    if (a[i] != b[j]) return a[i] < b[j];
    ++i, ++j;
  }
  return a.size() - i < b.size() - j;
}

}  // namespace shaker
