#pragma once
// Numbers as text, one printf format at a time: the tables, labels and command outputs all format
// through here, so a figure reads the same in every place it appears.

#include <string>

#include <nlohmann/json.hpp>

namespace shaker {

/// `x` through the printf format `format` (one double conversion, e.g. "%.3g").
std::string format_number(double x, const char* format = "%g");
/// The same, or `undefined` when x is not finite (NaN, inf).
std::string format_finite(double x, const char* format, const char* undefined = "n/a");
/// A JSON leaf as written in a label: a number with %g, a string as is, anything else as JSON.
std::string json_leaf_text(const nlohmann::json& v);
/// A step as a fraction of the contact time: "t_c/10" for 0.1, "0.3 t_c" when 1/f is not whole.
std::string fraction_of_contact_time_text(double fraction);

}  // namespace shaker
