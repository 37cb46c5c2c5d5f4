#include "util/number_format.h"

#include <cmath>
#include <cstdio>

namespace shaker {

std::string format_number(double x, const char* format) {
  char b[64];
  std::snprintf(b, sizeof b, format, x);
  return b;
}

std::string format_finite(double x, const char* format, const char* undefined) {
  return std::isfinite(x) ? format_number(x, format) : undefined;
}

std::string json_leaf_text(const nlohmann::json& v) {
  return v.is_number() ? format_number(v.get<double>()) : v.is_string() ? v.get<std::string>() : v.dump();
}

std::string fraction_of_contact_time_text(double fraction) {
  const double n = 1 / fraction;
  if (std::abs(n - std::round(n)) < 1e-6 * n) return "t_c/" + format_number(std::round(n));
  return format_number(fraction) + " t_c";
}

}  // namespace shaker
