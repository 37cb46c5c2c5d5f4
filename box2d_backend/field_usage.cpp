#include "box2d_backend/field_usage.h"

#include <algorithm>

#include "contact/contact_model.h"

namespace shaker::box2d {

namespace {

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0 &&
         (s.size() == prefix.size() || s[prefix.size()] == '/');
}

/// "" when Box2D uses the leaf, else why not.
std::string ignore_reason(const Scene& s, const std::string& p) {
  const bool walls = s.container.present && (s.container.floor || s.container.left || s.container.right);
  const bool vibrates = s.vibration.active();
  // A pair's k_n, nu_n are used only to derive its restitution when none is given.
  const bool pp_derived = !s.materials.pp.restitution;
  const bool pw_derived = walls && !s.materials.pw.restitution;
  const bool pw_given = s.source.is_object() && s.source.contains("materials") && s.source["materials"].is_object() &&
                        s.source["materials"].contains("particle_wall");

  // Harness-level fields: read by the runner for every backend.
  for (const char* harness : {"/description", "/seed", "/backend", "/run", "/observables", "/frames", "/outputs"})
    if (starts_with(p, harness)) return "";
  if ((starts_with(p, "/container/wall_height") || starts_with(p, "/container/wall_height_over_d")) &&
      !(s.container.left || s.container.right))
    return "no side walls: the wall height is not used";
  for (const char* geometry : {"/particles", "/container", "/vibration", "/gravity"})
    if (starts_with(p, geometry)) return "";

  if (p == "/contact_model") {
    auto names = contact_model_names();
    if (std::find(names.begin(), names.end(), s.contact_model) != names.end())
      return "Box2D has one contact model (box2d_rigid_impulse); a native model name does not apply";
    return "";
  }
  if (starts_with(p, "/time_step")) return "Box2D's step is set by box2d.steps_per_cycle (or box2d.static_dt)";

  for (int pass = 0; pass < 2; ++pass) {
    const std::string base = pass == 0 ? "/materials/particle_particle" : "/materials/particle_wall";
    if (!starts_with(p, base)) continue;
    if (pass == 1 && !walls) return "no walls: there are no particle-wall contacts";
    const std::string key = p.substr(base.size());
    // particle_particle also stands for particle_wall when the latter is not given.
    const bool derived = pass == 0 ? (pp_derived || (!pw_given && pw_derived)) : pw_derived;
    if (key == "/mu" || key == "/restitution") return "";
    if (key == "/k_n" || key == "/nu_n") {
      if (derived) return "";
      return "rigid contacts: the restitution is given, so no stiffness or dashpot is needed";
    }
    if (key == "/k_t") return "rigid contacts: Coulomb friction without a tangential spring";
    return "not a Box2D material parameter";
  }

  if (starts_with(p, "/native")) {
    // Clamping changes the e that (k_n, nu_n) give, so it is used when an e is derived.
    if (p == "/native/clamp_normal" && (pp_derived || pw_derived)) return "";
    return "a native-backend setting";
  }
  if (starts_with(p, "/box2d")) {
    if (p == "/box2d/steps_per_cycle" && !vibrates) return "the container does not vibrate: box2d.static_dt sets the step";
    if (p == "/box2d/static_dt" && vibrates) return "the container vibrates: box2d.steps_per_cycle sets the step";
    if (p == "/box2d/wall_thickness_over_d" && !walls) return "no walls";
    return "";
  }
  return "not read by the Box2D backend";
}

}  // namespace

std::vector<FieldUse> classify_fields(const Scene& s) {
  std::vector<FieldUse> out;
  out.reserve(s.leaves.size());
  for (const std::string& p : s.leaves) {
    std::string why = ignore_reason(s, p);
    out.push_back({p, why.empty(), why});
  }
  return out;
}

}  // namespace shaker::box2d
