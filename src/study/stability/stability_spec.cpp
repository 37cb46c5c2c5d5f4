#include "study/stability/stability_spec.h"

#include <set>

#include "backends/backend_table.h"
#include "util/spec_error.h"

namespace shaker {

nlohmann::json StabilityCase::to_json() const {
  return {{"name", name}, {"axis", axis}, {"value", value}, {"backend", backend}, {"set", set},
          {"allow_unstable", allow_unstable}, {"half_step", half_step}, {"note", note}, {"replicates", replicates}};
}

void apply_field(nlohmann::json& spec, const std::string& dotted_path, const nlohmann::json& value) {
  nlohmann::json* node = &spec;
  std::size_t start = 0;
  for (;;) {
    std::size_t dot = dotted_path.find('.', start);
    std::string key = dotted_path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty()) throw SpecError("set", "empty component in field path \"" + dotted_path + "\"");
    if (dot == std::string::npos) {
      if (value.is_null()) node->erase(key);
      else (*node)[key] = value;
      return;
    }
    if (!node->contains(key)) (*node)[key] = nlohmann::json::object();
    node = &(*node)[key];
    if (!node->is_object()) throw SpecError("set", "\"" + dotted_path + "\": \"" + key + "\" is not an object");
    start = dot + 1;
  }
}

StabilitySpec parse_stability_spec(const nlohmann::json& j) {
  if (!j.is_object()) throw SpecError("/", "expected an object with base and cases");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "description" && it.key() != "base" && it.key() != "cases" && it.key() != "replicates")
      throw SpecError("/" + it.key(), "unknown key (allowed: description, base, cases, replicates)");
  if (!j.contains("base") || !j["base"].is_object()) throw SpecError("/base", "expected the base scene spec (an object)");
  if (!j.contains("cases") || !j["cases"].is_array() || j["cases"].empty())
    throw SpecError("/cases", "expected a non-empty array of cases");
  StabilitySpec out;
  out.description = j.value("description", "");
  auto replicates = [](const nlohmann::json& v, const std::string& path) {
    if (!v.is_number_integer() || v.get<long>() < 1 || v.get<long>() > 20)
      throw SpecError(path, "expected an integer number of seeds in [1, 20]");
    return v.get<int>();
  };
  if (j.contains("replicates")) out.replicates = replicates(j["replicates"], "/replicates");
  std::set<std::string> names;
  const std::set<std::string> allowed = {"name", "axis", "value", "backend", "set", "allow_unstable", "half_step", "note", "replicates"};
  for (std::size_t k = 0; k < j["cases"].size(); ++k) {
    const nlohmann::json& c = j["cases"][k];
    const std::string path = "/cases/" + std::to_string(k);
    if (!c.is_object()) throw SpecError(path, "expected an object");
    for (auto it = c.begin(); it != c.end(); ++it)
      if (!allowed.count(it.key()))
        throw SpecError(path + "/" + it.key(), "unknown key (allowed: name, axis, value, backend, set, allow_unstable, half_step, note, replicates)");
    auto str = [&](const char* key) {
      if (!c.contains(key) || !c[key].is_string() || c[key].get<std::string>().empty())
        throw SpecError(path + "/" + key, "expected a non-empty string");
      return c[key].get<std::string>();
    };
    StabilityCase sc;
    sc.name = str("name");
    if (sc.name.find_first_of("/ \\") != std::string::npos) throw SpecError(path + "/name", "no '/', '\\' or spaces (it names a directory)");
    if (!names.insert(sc.name).second) throw SpecError(path + "/name", "duplicate case name \"" + sc.name + "\"");
    sc.axis = str("axis");
    sc.value = str("value");
    sc.backend = str("backend");
    (void)find_backend(sc.backend, path + "/backend");
    sc.set = c.value("set", nlohmann::json::object());
    if (!sc.set.is_object()) throw SpecError(path + "/set", "expected an object of field path -> value");
    for (const char* key : {"allow_unstable", "half_step"})
      if (c.contains(key) && !c[key].is_boolean()) throw SpecError(path + "/" + key, "expected true or false");
    sc.allow_unstable = c.value("allow_unstable", false);
    sc.half_step = c.value("half_step", true);
    if (c.contains("note") && !c["note"].is_string()) throw SpecError(path + "/note", "expected a string");
    sc.note = c.value("note", "");
    sc.replicates = c.contains("replicates") ? replicates(c["replicates"], path + "/replicates") : out.replicates;
    sc.spec = j["base"];
    sc.spec["backend"] = sc.backend;
    for (auto it = sc.set.begin(); it != sc.set.end(); ++it) {
      try {
        apply_field(sc.spec, it.key(), it.value());
      } catch (const SpecError& e) {
        throw SpecError(path + "/set/" + it.key(), std::string(e.what()).substr(e.path().size() + 2));
      }
    }
    out.cases.push_back(std::move(sc));
  }
  return out;
}

nlohmann::json replicate_spec(const nlohmann::json& spec, int k) {
  nlohmann::json s = spec;
  if (k > 0) s["seed"] = spec.value("seed", 1L) + k;  // 1: the scene's default seed
  return s;
}

}  // namespace shaker
