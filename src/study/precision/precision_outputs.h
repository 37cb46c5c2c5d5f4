#pragma once
// What the contact-level precision study writes: contact_precision.csv, its JSON rows, and the
// "time to reach |e error| < eps" table (the cheapest setting of a backend that gets there).

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/precision/contact_precision.h"

namespace shaker {

inline constexpr double kPrecisionEpsilons[] = {1e-2, 1e-3};
/// The case the time-to-error table is taken on.
inline constexpr const char* kTimeToErrorCase = "normal_pair";

/// The cheapest (fewest steps) setting of kTimeToErrorCase whose |e error| is below eps.
struct TimeToError {
  std::string backend;
  double eps = 0;
  const PrecisionRow* row = nullptr;  ///< null: not reached
};

TimeToError time_to_error(const std::vector<PrecisionRow>& rows, const std::string& backend, double eps);
/// "1e-02" for 0.01.
std::string eps_label(double eps);
/// %.10g, or "n/a" when not finite (the CSV's and the Markdown cells' numbers).
std::string precision_number(double x, const char* format = "%.10g");
std::string precision_csv(const std::vector<PrecisionRow>& rows, const std::vector<TimeToError>& tte);
nlohmann::json precision_rows_json(const std::vector<PrecisionRow>& rows);
nlohmann::json time_to_error_json(const std::vector<TimeToError>& tte);
/// What `shaker precision` prints: the case table, the time-to-error table and each rigid backend's
/// restitution settings, in Markdown.
std::string precision_markdown(const std::vector<PrecisionRow>& rows, const std::vector<TimeToError>& tte,
                               const nlohmann::json& closed, const nlohmann::json& settings,
                               const std::filesystem::path& csv, int repeat, int phases);

}  // namespace shaker
