#include "app/spec_reference.h"

#include <unistd.h>

#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "backends/backend_table.h"
#include "scene/field_docs.h"
#include "scene/json_object.h"
#include "scene/saved_state.h"
#include "scene/scene_json.h"

namespace shaker {
namespace {

using nlohmann::json;

// Scenes that between them make the loader read every field: a generated bed with every optional
// block written out (so that each backend classifies each leaf), an explicit particle list, and the
// alternatives that exclude each other (count / bed_depth_over_d / list, dt / fraction, a lean as
// one number or per wall, settle as a switch or a block).
std::vector<json> coverage_specs() {
  const json materials = {
      {"particle_particle", {{"k_n", 5289}, {"nu_n", 0.008337}, {"k_t", 5289}, {"mu", 1.0}}},
      {"particle_wall",
       {{"k_n", 10580}, {"restitution", 0.8}, {"k_t", 10580}, {"mu", 1.0}, {"side_friction_phase_deg", {{0, 180}}}}}};
  json full = {
      {"description", "every optional block written out"},
      {"seed", 1},
      {"backend", "native"},
      {"contact_model", "paper_linear"},
      {"gravity", 9.81},
      {"particles",
       {{"diameter", {{"min", 0.0009}, {"max", 0.0011}}}, {"density", 2500}, {"inertia", "solid_sphere"}, {"count", 100}}},
      {"container",
       {{"width_over_d", 20}, {"wall_height_over_d", 60}, {"walls", {"floor", "left", "right"}},
        {"wall_tilt_deg", {{"left", 2}, {"right", 3}}}}},
      {"vibration", {{"frequency", 20}, {"amplitude_over_d", 1.0}, {"ramp_cycles", 1}}},
      {"materials", materials},
      {"time_step", {{"dt", 3.5e-6}}},
      {"run",
       {{"settle", {{"min_time", 0.1}, {"max_time", 1.0}, {"ke_per_particle_over_mgd", 0.001}, {"check_interval", 0.01}}},
        {"warmup_cycles", 5},
        {"measure_cycles", 100},
        {"duration", 0},
        {"until", {{"observables.convection.left.band_dy_rel_over_d_per_cycle", {{"ci_half_width_abs", 0.004}}},
                   {"max_cycles", 400}}}}},
      {"observables", {"displacement_field", "convection", "wall_shear", "wall_contacts", "bed_state", "momentum_closure", "surface_profile", "frames"}},
      {"frames", {{"per_cycle", 8}, {"cycles", {0, 10}}, {"formats", {"vtp", "lammps"}}}},
      {"native",
       {{"clamp_normal", false}, {"coulomb_cap", "positive_normal"}, {"skin_over_d", 0.2}, {"max_overlap_fraction", 0.1},
        {"ke_blowup_factor", 100}, {"guard_interval", 64}, {"sort_interval", 16}, {"thread_split", "measured"}}},
      {"box2d",
       {{"steps_per_cycle", 2000}, {"velocity_iterations", 8}, {"position_iterations", 3}, {"restitution_threshold", 0.002},
        {"length_unit", 0.001}, {"static_dt", 2.5e-5}, {"wall_thickness_over_d", 5}, {"max_overlap_fraction", 0.1},
        {"overlap_check_interval", 4}}}};
  json list = {{"particles", {{"list", {{{"x", 0.005}, {"y", 0.002}, {"d", 0.001}, {"vx", 0}, {"vy", 0}, {"omega", 0}}}},
                              {"density", 2500}}},
               {"container", {{"width", 0.01}, {"wall_height", 0.02}, {"wall_tilt_deg", 0}}},
               {"vibration", {{"frequency", 20}, {"amplitude", 0.001}}},
               {"materials", {{"particle_particle", materials["particle_particle"]}}},
               {"time_step", {{"fraction_of_contact_time", 0.1}}},
               {"run", {{"settle", false}, {"measure_cycles", 1}}}};
  json depth = full;
  depth["particles"].erase("count");
  depth["particles"]["bed_depth_over_d"] = 5;
  depth["vibration"] = {{"frequency", 20}, {"gamma", 1.5}};
  depth["materials"]["particle_wall"] = {{"k_n", 10580}, {"nu_n", 0.01667}};
  depth["contact_model"] = "frictionless";
  json still = list;
  still.erase("vibration");
  still["run"] = {{"duration", 0.01}};
  still["box2d"] = {{"static_dt", 2.5e-5}};
  json saved = list;  // particles.from_state: the file is made by spec_reference_markdown
  saved["particles"] = {{"from_state", ""}, {"density", 2500}};
  return {full, list, depth, still, saved};
}

/// A one-disc state file for the from_state coverage spec, removed when it goes out of scope.
struct CoverageStateFile {
  std::filesystem::path file = std::filesystem::temp_directory_path() / ("shaker-spec-reference-" + std::to_string(::getpid()) + ".state");
  CoverageStateFile() {
    SavedState s;
    s.backend = "native", s.phase = "settled", s.d_mean = 0.001;
    s.particles = {{0.005, 0.0005, 0.001, 0, 0, 0}};
    write_saved_state(file, s);
  }
  ~CoverageStateFile() {
    std::error_code ec;
    std::filesystem::remove(file, ec);
  }
};

struct Use {
  std::set<std::string> used, ignored;  ///< backend display names
};

std::string backends_text(const Use& u) {
  std::string used, partly, ignored;
  std::size_t all = 0;
  for (const auto& b : backend_table()) {
    const bool uses = u.used.count(b.display_name) > 0, ignores = u.ignored.count(b.display_name) > 0;
    if (uses && !ignores) used += (used.empty() ? "" : ", ") + b.display_name, ++all;
    if (uses && ignores) partly += (partly.empty() ? "" : ", ") + b.display_name + " (depending on the other fields)";
    if (!uses && ignores) ignored += (ignored.empty() ? "" : " and ") + b.display_name;
  }
  if (all == backend_table().size()) return "all";
  std::string s = used;
  if (!partly.empty()) s += (s.empty() ? "" : ", ") + partly;
  if (!ignored.empty()) s += (s.empty() ? "" : "; ") + ignored + (ignored.find(" and ") == std::string::npos ? " ignores it" : " ignore it");
  return s;
}

std::string cell(std::string s) {
  for (std::size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\|");
  return s;
}

std::string allowed_text(const FieldRecord& r) {
  if (!r.allowed.empty()) {
    std::string s;
    for (const auto& a : r.allowed) s += (s.empty() ? "" : ", ") + ("`" + a + "`");
    return "one of " + s;
  }
  return r.range == "finite" ? "any finite number" : r.range;
}

}  // namespace

std::string spec_reference_markdown() {
  FieldLog log;
  std::map<std::string, Use> use;
  CoverageStateFile state_file;
  for (json spec : coverage_specs()) {
    if (spec["particles"].contains("from_state")) spec["particles"]["from_state"] = state_file.file.string();
    const Scene s = parse_scene(spec);
    for (const auto& b : backend_table()) {
      for (const auto& f : b.used_fields(s)) use[generic_pointer(f)].used.insert(b.display_name);
      for (const auto& f : b.ignored_fields(s)) use[generic_pointer(f)].ignored.insert(b.display_name);
    }
  }
  // Every field read must be described, and every description must be of a field read.
  std::set<std::string> described;
  std::string missing, stale;
  for (const FieldDoc& d : scene_field_docs()) {
    described.insert(d.pointer);
    if (!log.fields.count(d.pointer)) stale += " " + d.pointer;
  }
  for (const auto& [p, r] : log.fields)
    if (!described.count(p)) missing += " " + p + " (" + r.type + ")";
  if (!missing.empty() || !stale.empty())
    throw std::logic_error("spec reference out of step with the loader:" +
                           (missing.empty() ? "" : " fields without a description (src/scene/field_docs.cpp):" + missing) +
                           (stale.empty() ? "" : "; descriptions of fields the loader does not read:" + stale));

  std::ostringstream o;
  o << "# Spec reference\n\n"
       "Every field of a scene spec, as the loader reads it. This page is generated by `shaker spec-reference` "
       "from the loader's own checks (type, allowed range, default) and the field descriptions in "
       "`src/scene/field_docs.cpp`; a test fails when it is stale. Units are SI throughout (m, kg, s, N). "
       "Fields are named as `--set` takes them (`materials.particle_wall.mu`). \"Backends\" says which backend uses a field and which ignores it (a run lists the ignored fields it "
       "was given in `result.json` `ignored_fields` and on stderr). `[]` stands for any index of a list.\n\n"
       "An unknown key, a value out of range or of the wrong type is refused (exit status 2) with the field's "
       "JSON pointer; `shaker validate SPEC` prints the scene resolved, with the defaults it relies on.\n";
  std::string section;
  for (const FieldDoc& d : scene_field_docs()) {
    const FieldRecord& r = log.fields.at(d.pointer);
    const std::string top = d.pointer.substr(1, d.pointer.find('/', 1) == std::string::npos ? std::string::npos
                                                                                          : d.pointer.find('/', 1) - 1);
    const bool leaf_of_root = d.pointer.find('/', 1) == std::string::npos;
    const std::string s = leaf_of_root && r.type != "object" ? "top level" : top;
    if (s != section) {
      section = s;
      o << "\n## " << (s == "top level" ? "Top level" : "`" + s + "`") << "\n\n"
        << "| field | type | unit | allowed | default | backends | meaning |\n"
        << "|---|---|---|---|---|---|---|\n";
    }
    const std::string type = r.type == "any" ? d.type : r.type;
    const std::string def = !d.default_text.empty() ? d.default_text : r.default_text.empty() ? "—" : "`" + r.default_text + "`";
    auto u = use.find(d.pointer);
    std::string backends = u != use.end() ? backends_text(u->second) : "";
    if (backends.empty()) backends = r.type == "object" ? "" : "all";
    o << "| <a id=\"" << field_anchor(d.pointer) << "\"></a>`" << field_anchor(d.pointer) << "` | " << cell(type) << " | "
      << cell(d.unit) << " | " << cell(allowed_text(r)) << " | " << cell(def) << " | " << cell(backends) << " | "
      << cell(d.meaning) << " |\n";
  }
  o << "\n## Sweeps\n\n"
       "Read before the loader sees a point: a spec with any of these keys is an experiment, and each of its "
       "points is a scene spec as above (docs and examples: `experiments/README.md`).\n\n"
       "| field | type | meaning |\n|---|---|---|\n";
  for (const FieldDoc& d : sweep_field_docs())
    o << "| <a id=\"" << field_anchor(d.pointer) << "\"></a>`" << field_anchor(d.pointer) << "` | " << cell(d.type) << " | "
      << cell(d.meaning) << " |\n";
  return o.str();
}

}  // namespace shaker
