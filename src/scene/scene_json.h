#pragma once
// Strict parsing of a scene spec (JSON, SI units) into a Scene. Unknown keys, wrong types,
// out-of-range values and impossible geometry throw SpecError naming the JSON path.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace shaker {

/// Reads a file as JSON; malformed JSON is a SpecError with the line and column.
/// The backends whose settings block the scene schema holds (NativeSettings, Box2DSettings): the
/// values "backend" may take. The backend table has exactly one row per name (tested).
const std::vector<std::string>& backend_block_names();

nlohmann::json load_json_file(const std::string& path);

/// Applies "a.b.c=value" (value parsed as JSON, else taken as a string) to `spec`.
void apply_override(nlohmann::json& spec, const std::string& assignment);

/// Parses and validates one scene (no sweep keys).
Scene parse_scene(const nlohmann::json& spec);

/// JSON pointers of every leaf (number, string, bool, null, or an array of scalars) of `j`.
std::vector<std::string> json_leaves(const nlohmann::json& j);

}  // namespace shaker

namespace shaker {
/// The resolved scene with every default filled in (SI), as `validate` prints it.
nlohmann::json scene_to_json(const Scene& scene);
}  // namespace shaker
