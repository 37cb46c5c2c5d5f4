#include "scene/default_notes.h"

#include <sstream>

#include "contact/contact_law.h"
#include "util/number_format.h"

namespace shaker {

namespace {


const nlohmann::json* block(const nlohmann::json& spec, const char* pair) {
  if (!spec.is_object() || !spec.contains("materials") || !spec["materials"].is_object()) return nullptr;
  const nlohmann::json& m = spec["materials"];
  return m.contains(pair) && m[pair].is_object() ? &m[pair] : nullptr;
}

}  // namespace

std::vector<std::string> default_notes(const nlohmann::json& spec, const Scene& s) {
  std::vector<std::string> out;
  const nlohmann::json* pp = block(spec, "particle_particle");
  const nlohmann::json* pw = block(spec, "particle_wall");
  if (!pw && s.container.present) {
    std::string e;
    try {
      e = ", so a particle's restitution against a wall is e_w = " + format_number(resolve_contact(s).pw_mean.e, "%.4g") +
          " (a wall's effective mass is the particle's, not half of it as for a pair)";
    } catch (const std::exception&) {
    }
    out.push_back("materials.particle_wall is not given: the particle-wall contact copies particle_particle's "
                  "k_n, damping, k_t and mu" + e);
  }
  for (const auto& [name, b] : {std::pair{"particle_particle", pp}, std::pair{"particle_wall", pw}}) {
    if (!b) continue;
    if (!b->contains("k_t")) out.push_back(std::string("materials.") + name + ".k_t is not given: it defaults to k_n (" + format_number((*b).value("k_n", 0.0), "%.4g") + " N/m)");
    if (!b->contains("mu")) out.push_back(std::string("materials.") + name + ".mu is not given: it defaults to 0 (no friction)");
  }
  return out;
}

}  // namespace shaker
