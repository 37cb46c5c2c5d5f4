#pragma once
// Which leaves of a scene spec (JSON pointers, Scene::leaves) the Box2D backend uses and which it
// ignores, with the reason. Every leaf is exactly one of the two.

#include <string>
#include <vector>

#include "scene/scene.h"

namespace shaker::box2d {

struct FieldUse {
  std::string pointer;
  bool used = false;
  std::string reason;  ///< why it is ignored (empty when used)
};

/// One entry per leaf of scene.leaves, in the same order.
std::vector<FieldUse> classify_fields(const Scene& scene);

}  // namespace shaker::box2d
