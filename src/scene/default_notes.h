#pragma once
// What a spec leaves to a default that changes the physics, said in words, so that `validate`
// tells a user what was chosen for them (a missing particle_wall block, k_t, mu).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace shaker {

/// One sentence per physics default the spec relies on; empty when it states them all.
std::vector<std::string> default_notes(const nlohmann::json& spec, const Scene& scene);

}  // namespace shaker
