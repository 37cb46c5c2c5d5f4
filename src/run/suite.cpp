#include "run/suite.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "scene/json_object.h"
#include "util/spec_error.h"

namespace shaker {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

const json& array_at(JsonObject& o, const std::string& key, bool required) {
  static const json empty = json::array();
  const json* v = o.raw(key);
  if (!v) {
    if (required) throw SpecError(o.path_of(key), "missing (a list is required)");
    return empty;
  }
  if (!v->is_array()) throw SpecError(o.path_of(key), "expected a list, got " + json_type_name(*v) + " " + v->dump());
  return *v;
}

std::string string_at(const json& v, const std::string& path) {
  if (!v.is_string()) throw SpecError(path, "expected a string, got " + json_type_name(v) + " " + v.dump());
  return v.get<std::string>();
}

SuiteTier parse_tier(const std::string& name, const json& j, const std::string& path, const fs::path& base) {
  if (!j.is_object()) throw SpecError(path, "expected an object, got " + json_type_name(j));
  JsonObject o(j, path);
  SuiteTier t;
  t.name = name;
  const json& sets = array_at(o, "sets", false);
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const std::string p = o.path_of("sets") + "/" + std::to_string(i);
    std::string s = string_at(sets[i], p);
    if (s.find('=') == std::string::npos || s.front() == '=') throw SpecError(p, "expected json.path=value, got \"" + s + "\"");
    t.sets.push_back(s);
  }
  if (auto out = o.string("out", {})) t.out = (base / *out).lexically_normal();
  if (auto out = o.string("report_out", {})) t.report_out = (base / *out).lexically_normal();
  const json& inputs = array_at(o, "report_inputs", false);
  for (std::size_t i = 0; i < inputs.size(); ++i)
    t.report_inputs.push_back((base / string_at(inputs[i], o.path_of("report_inputs") + "/" + std::to_string(i))).lexically_normal());
  t.quiet = o.boolean("quiet", false);
  o.finish();
  return t;
}

SuiteExperiment parse_experiment(const json& j, const std::string& path, const fs::path& base,
                                 const std::vector<std::string>& tier_names) {
  if (!j.is_object()) throw SpecError(path, "expected an object with a \"name\", got " + json_type_name(j));
  JsonObject o(j, path);
  SuiteExperiment e;
  auto name = o.string("name", {});
  if (!name || name->empty()) throw SpecError(o.path_of("name"), "missing (each experiment needs a name)");
  e.name = *name;
  e.spec = (base / o.string("spec", {}, e.name + ".json")).lexically_normal();
  if (!fs::is_regular_file(e.spec))
    throw SpecError(o.has("spec") ? o.path_of("spec") : o.path_of("name"),
                    "unknown experiment \"" + e.name + "\": no spec file " + e.spec.string());
  e.allow_unstable = o.boolean("allow_unstable", false);
  (void)o.string("note", {});
  if (o.object("tiers")) {  // checks it is an object
    const json& tj = j["tiers"];
    for (auto it = tj.begin(); it != tj.end(); ++it) {
      const std::string tp = o.path_of("tiers") + "/" + it.key();
      if (std::find(tier_names.begin(), tier_names.end(), it.key()) == tier_names.end()) {
        std::string hint = did_you_mean(it.key(), tier_names);
        throw SpecError(tp, "unknown tier" + (hint.empty() ? "" : "; did you mean \"" + hint + "\"?") +
                                " (the suite's tiers: " + join(tier_names) + ")");
      }
      if (!it.value().is_object()) throw SpecError(tp, "expected an object, got " + json_type_name(it.value()));
      JsonObject to(it.value(), tp);
      if (auto b = to.string("backend", {})) e.tier_backend[it.key()] = *b;
      const json& sets = array_at(to, "sets", false);
      for (std::size_t i = 0; i < sets.size(); ++i) {
        const std::string p = to.path_of("sets") + "/" + std::to_string(i);
        std::string s = string_at(sets[i], p);
        if (s.find('=') == std::string::npos || s.front() == '=')
          throw SpecError(p, "expected json.path=value, got \"" + s + "\"");
        e.tier_sets[it.key()].push_back(s);
      }
      to.finish();
    }
  }
  o.finish();
  return e;
}

}  // namespace

bool is_suite(const json& j) { return j.is_object() && j.contains("experiments"); }

Suite parse_suite(const json& j, const fs::path& file) {
  if (!j.is_object()) throw SpecError("", "a suite is an object with \"experiments\" and \"tiers\"");
  JsonObject o(j, "");
  Suite s;
  s.file = file;
  const fs::path base = file.parent_path();
  (void)o.string("description", {});
  // Tiers first: the experiments' per-tier options name them.
  std::vector<std::string> tier_names;
  if (const json* tiers = o.raw("tiers")) {
    if (!tiers->is_object()) throw SpecError("/tiers", "expected an object of tier name -> options");
    for (auto it = tiers->begin(); it != tiers->end(); ++it) {
      s.tiers.push_back(parse_tier(it.key(), it.value(), "/tiers/" + it.key(), base));
      tier_names.push_back(it.key());
    }
  }
  const json& list = array_at(o, "experiments", true);
  if (list.empty()) throw SpecError("/experiments", "empty (name at least one experiment)");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = "/experiments/" + std::to_string(i);
    SuiteExperiment e = parse_experiment(list[i], path, base, tier_names);
    if (!names.insert(e.name).second) throw SpecError(path + "/name", "experiment \"" + e.name + "\" is listed twice");
    s.experiments.push_back(std::move(e));
  }
  o.finish();
  return s;
}

const SuiteTier& find_tier(const Suite& suite, const std::string& name) {
  std::vector<std::string> names;
  for (const auto& t : suite.tiers) {
    if (t.name == name) return t;
    names.push_back(t.name);
  }
  std::string hint = did_you_mean(name, names);
  throw SpecError("--tier", "unknown tier \"" + name + "\"" + (hint.empty() ? "" : "; did you mean \"" + hint + "\"?") +
                                " (the suite's tiers: " + join(names) + ")");
}

std::vector<const SuiteExperiment*> select_experiments(const Suite& suite, const std::string& only) {
  std::vector<const SuiteExperiment*> out;
  if (only.empty()) {
    for (const auto& e : suite.experiments) out.push_back(&e);
    return out;
  }
  std::vector<std::string> names;
  for (const auto& e : suite.experiments) names.push_back(e.name);
  std::set<std::string> wanted;
  std::stringstream ss(only);
  for (std::string w; std::getline(ss, w, ',');) {
    if (std::find(names.begin(), names.end(), w) == names.end()) {
      std::string hint = did_you_mean(w, names);
      throw SpecError("--only", "unknown experiment \"" + w + "\"" + (hint.empty() ? "" : "; did you mean \"" + hint + "\"?") +
                                    " (the suite's experiments: " + join(names) + ")");
    }
    wanted.insert(w);
  }
  for (const auto& e : suite.experiments)  // the suite's order, not the flag's
    if (wanted.count(e.name)) out.push_back(&e);
  return out;
}

}  // namespace shaker
