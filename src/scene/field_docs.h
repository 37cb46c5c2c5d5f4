#pragma once
// The unit and meaning of every spec field, by its generic JSON pointer (array indices as "[]").
// Type, range and default are not written here: the loader's getters state them and the spec
// reference takes them from there (app/spec_reference.h).

#include <string>
#include <vector>

namespace shaker {

struct FieldDoc {
  std::string pointer;
  std::string unit;     ///< SI unit, "-" for a pure number, "" for a section or a name
  std::string meaning;
  std::string type;     ///< only where the loader takes the value whole ("any"): its shape in words
  std::string default_text;  ///< only where the default is not a constant of the getter
};

/// The scene fields (read by the loader), in the order of the reference page.
const std::vector<FieldDoc>& scene_field_docs();
/// The sweep fields (read by the sweep expansion before the loader sees a point).
const std::vector<FieldDoc>& sweep_field_docs();

/// The reference page's anchor of a field ("materials.particle_particle.k_n" for
/// /materials/particle_particle/k_n): docs/spec_reference.md#<anchor>.
std::string field_anchor(const std::string& pointer);

}  // namespace shaker
