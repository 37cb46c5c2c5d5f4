#pragma once
// The machine a figure was measured on, recorded beside every timing (result.json, bench, precision,
// stability): CPU model, core count and the load average at the time.

#include <nlohmann/json.hpp>

namespace shaker {

/// {"cpu": model name, "load_average": [1, 5, 15 min], "cores": n}.
nlohmann::json host_info();

}  // namespace shaker
