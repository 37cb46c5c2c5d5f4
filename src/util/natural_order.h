#pragma once
// Text order that reads numbers as numbers: "f=5" < "f=10" < "f=20" (legends, series, tables).

#include <string>

namespace shaker {

/// True when `a` sorts before `b`, comparing runs of digits (with a decimal point) by value.
bool natural_less(const std::string& a, const std::string& b);

}  // namespace shaker
