#pragma once
// Entry points of the Box2D 2.4.1 backend (the backend table's "box2d" row).

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/backend.h"

namespace shaker {

std::unique_ptr<Backend> create_box2d_backend(const Scene& scene, int threads);
nlohmann::json describe_box2d(const Scene& scene);
std::vector<std::string> box2d_ignored_fields(const Scene& scene);

}  // namespace shaker
