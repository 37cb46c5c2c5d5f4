#pragma once
// The short human summary printed after each run (the full record is result.json).

#include <string>

#include <nlohmann/json.hpp>

namespace shaker {

std::string summarize_result(const std::string& label, const nlohmann::json& result);

}  // namespace shaker
