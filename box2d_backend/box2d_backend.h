#pragma once
// Entry points of the Box2D 2.4.1 backend (the backend table's "box2d" row).

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backend/backend.h"

namespace shaker {

/// A Box2D world for the scene. `threads` is recorded but unused: Box2D 2.4.1 is single-threaded.
std::unique_ptr<Backend> create_box2d_backend(const Scene& scene, int threads);
/// Effective settings and derived values (units, dt, iterations, materials, threshold, ignored fields).
nlohmann::json describe_box2d(const Scene& scene);
/// JSON pointers of the scene's leaves (Scene::leaves) that Box2D does not use.
std::vector<std::string> box2d_ignored_fields(const Scene& scene);
/// The complement: leaves Box2D uses. Together with the ignored ones they are exactly the leaves.
std::vector<std::string> box2d_used_fields(const Scene& scene);

}  // namespace shaker
