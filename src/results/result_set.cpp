#include "results/result_set.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <tuple>

#include "scene/reference_configuration.h"
#include "scene/scene_json.h"
#include "util/number_format.h"
#include "util/spec_error.h"

namespace shaker::report {

namespace fs = std::filesystem;
using nlohmann::json;

bool is_finished_status(const std::string& s) { return s == "ok" || s == "suspect" || s == "unsettled"; }

bool is_work_precision_path(const fs::path& file) {
  for (const auto& part : file.parent_path())
    if (part == "work_precision") return true;
  return false;
}

const std::vector<int>& ResultSet::runs_at(int config, int point) const {
  static const std::vector<int> none;
  auto it = cells_.find({config, point});
  return it == cells_.end() ? none : it->second;
}

json point_spec_of(const json& source, const json& record) {
  json p = source.is_object() ? source : json::object();
  // The configuration (backend, contact model, backend settings) and the replicate (seed) are not
  // part of the scene; the description is free text. What a run measures (observables, frames)
  // changes no bit of its motion, so runs that measure more are still the same scene.
  for (const char* k : {"backend", "contact_model", "seed", "description", "observables", "frames"}) p.erase(k);
  for (const auto& block : backend_block_names()) p.erase(block);
  // A generated bed given as "count" or as "bed_depth_over_d" is the same scene when the resolved
  // particle count is the same: key it by that count, so the two spellings meet at one point.
  // Side walls leaning by 0 degrees are the vertical container: the same point as a spec without a lean.
  if (p.contains("container") && p["container"].is_object() && p["container"].contains("wall_tilt_deg")) {
    const json& t = p["container"]["wall_tilt_deg"];
    bool zero = t.is_number() && t.get<double>() == 0;
    if (t.is_object()) {
      zero = true;
      for (const auto& [k, v] : t.items()) zero = zero && v.is_number() && v.get<double>() == 0;
    }
    if (zero) p["container"].erase("wall_tilt_deg");
  }
  if (p.contains("particles") && p["particles"].is_object() && !p["particles"].contains("list") &&
      record.contains("particles") && record["particles"].is_number_integer()) {
    p["particles"].erase("bed_depth_over_d");
    p["particles"]["count"] = record["particles"];
  }
  return p;
}

json without_paths(const json& spec, const std::vector<std::string>& pointers) {
  json out = spec;
  for (const auto& ptr : pointers) {
    json::json_pointer p(ptr);
    if (!out.contains(p)) continue;
    json& parent = out[p.parent_pointer()];
    if (parent.is_object()) parent.erase(p.back());
  }
  return out;
}

namespace {

std::string leaf_text(const json& v) { return json_leaf_text(v); }

std::string path_text(const std::string& ptr) {
  std::string s = ptr.substr(ptr.empty() ? 0 : 1);
  std::replace(s.begin(), s.end(), '/', '.');
  return s;
}

/// The block of the run's own backend (e.g. "native": {...}) as "k=v, ..." (empty when absent).
std::string backend_settings(const json& source, const std::string& backend) {
  if (!source.is_object() || !source.contains(backend) || !source[backend].is_object() || source[backend].empty())
    return "";
  std::string out;
  for (const auto& ptr : json_leaves(source[backend])) {
    out += (out.empty() ? "" : ", ") + path_text(ptr) + "=" + leaf_text(source[backend][json::json_pointer(ptr)]);
  }
  return out;
}

/// A directory holding stability.json is a stability map (docs/stability.md): its runs are cases of
/// the map, not configurations or scene points, so only its summary is read.
bool is_stability_dir(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "stability.json", ec);
}

void collect_files(const fs::path& input, const fs::path& exclude, std::vector<fs::path>& out,
                   std::vector<fs::path>& stability) {
  std::error_code ec;
  if (!fs::exists(input, ec)) throw SpecError(input.string(), "no such file or directory");
  if (fs::is_regular_file(input, ec)) {
    out.push_back(input);
    return;
  }
  const fs::path ex = exclude.empty() ? fs::path() : fs::weakly_canonical(exclude, ec);
  if (is_stability_dir(input)) {
    stability.push_back(input / "stability.json");
    return;
  }
  for (fs::recursive_directory_iterator it(input, fs::directory_options::skip_permission_denied, ec), end;
       it != end; it.increment(ec)) {
    if (ec) break;
    if (!ex.empty() && it->is_directory(ec) && fs::weakly_canonical(it->path(), ec) == ex) {
      it.disable_recursion_pending();  // the report's own output is not an input
      continue;
    }
    if (it->is_directory(ec) && is_stability_dir(it->path())) {
      stability.push_back(it->path() / "stability.json");
      it.disable_recursion_pending();
      continue;
    }
    if (it->path().filename() == "result.json" && it->is_regular_file(ec)) out.push_back(it->path());
  }
}

std::string seed_text(const json& r) {
  if (!r.contains("seed")) return "?";
  const json& s = r["seed"];
  if (s.is_number_unsigned()) return std::to_string(s.get<unsigned long long>());
  if (s.is_number_integer()) return std::to_string(s.get<long long>());
  return s.dump();
}

double sort_key(double x) { return std::isfinite(x) ? x : 1e300; }

}  // namespace

std::vector<std::string> differing_leaves(const std::vector<json>& specs) {
  std::set<std::string> all;
  std::vector<std::vector<std::string>> leaves;
  for (const auto& s : specs) {
    leaves.push_back(json_leaves(s));
    all.insert(leaves.back().begin(), leaves.back().end());
  }
  std::vector<std::string> varying;
  for (const auto& ptr : all) {
    json::json_pointer p(ptr);
    bool same = true;
    for (std::size_t i = 1; i < specs.size() && same; ++i) {
      const bool a = specs[0].contains(p), b = specs[i].contains(p);
      same = a == b && (!a || specs[0][p] == specs[i][p]);
    }
    if (!same) varying.push_back(ptr);
  }
  std::vector<std::string> out;
  for (const auto& s : specs) {
    std::string t;
    for (const auto& ptr : varying) {
      json::json_pointer p(ptr);
      t += (t.empty() ? "" : ", ") + path_text(ptr) + "=" + (s.contains(p) ? leaf_text(s[p]) : "(unset)");
    }
    out.push_back(t);
  }
  return out;
}

std::string file_label(const std::string& label) {
  std::string s;
  for (char c : label) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
  while (s.find("__") != std::string::npos) s.replace(s.find("__"), 2, "_");
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s;
}

ResultSet load_result_set(const std::vector<fs::path>& dirs, const fs::path& exclude) {
  ResultSet rs;
  rs.inputs = dirs;
  std::vector<fs::path> files;
  for (const auto& d : dirs) collect_files(d, exclude, files, rs.stability_maps);
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  rs.files_found = files.size();

  std::map<std::string, int> config_index, point_index;
  std::map<std::tuple<int, int, std::string>, fs::path> seen;  // duplicate (config, point, seed)
  std::map<std::tuple<int, int, std::string>, std::size_t> seen_run;  // its index in rs.runs
  std::map<std::string, fs::path> seen_wp;                        // duplicate work-precision spec
  std::vector<Configuration> configs;
  std::vector<ScenePoint> points;
  for (const auto& f : files) {
    json r;
    try {
      std::ifstream in(f);
      r = json::parse(in);
    } catch (const std::exception& e) {
      rs.skipped.push_back({f, std::string("unreadable JSON: ") + e.what()});
      continue;
    }
    if (!r.is_object()) {
      rs.skipped.push_back({f, "not a result record (not a JSON object)"});
      continue;
    }
    const std::string status = r.contains("status") && r["status"].is_string() ? r["status"].get<std::string>() : "";
    if (!is_finished_status(status)) {
      rs.skipped.push_back({f, status.empty() ? "no status (unfinished)" : "status \"" + status + "\""});
      continue;
    }
    RunRecord run;
    run.file = f;
    run.status = status;
    run.backend = r.value("backend", std::string("?"));
    run.contact_model = r.contains("contact_model") && r["contact_model"].is_string()
                            ? r["contact_model"].get<std::string>() : std::string("?");
    run.seed = seed_text(r);
    const json source = r.contains("/spec/source"_json_pointer) ? r["/spec/source"_json_pointer] : json::object();
    if (is_work_precision_path(f)) {
      // The whole spec (with its seed and backend blocks) is the setting; the description is free text.
      json key = source;
      if (key.is_object()) key.erase("description");
      const std::string k = run.backend + "|" + run.contact_model + "|" + key.dump();
      if (auto s = seen_wp.find(k); s != seen_wp.end()) {
        rs.skipped.push_back({f, "duplicate of " + s->second.string() + " (same work-precision setting and seed)"});
        continue;
      }
      seen_wp[k] = f;
      run.result = std::move(r);
      rs.work_precision.push_back(std::move(run));
      continue;
    }

    Configuration c;
    c.backend = run.backend;
    c.contact_model = run.contact_model;
    c.label = run.backend + "/" + run.contact_model;
    const std::string settings = backend_settings(source, run.backend);
    c.key = c.label + "|" + settings;
    if (!settings.empty()) c.label += " (" + settings + ")";
    auto [cit, cnew] = config_index.emplace(c.key, static_cast<int>(configs.size()));
    if (cnew) configs.push_back(c);
    run.config = cit->second;

    ScenePoint p;
    p.spec = point_spec_of(source, r);
    p.key = p.spec.dump();
    auto [pit, pnew] = point_index.emplace(p.key, static_cast<int>(points.size()));
    if (pnew) {
      p.facts = scene_facts(source, r);
      points.push_back(p);
    } else {
      // Without a given restitution the point's e is the resolved one, which is backend-specific:
      // the paper model's run decides when there is one.
      SceneFacts& f = points[static_cast<std::size_t>(pit->second)].facts;
      // The point's facts come from the first run whose spec parses (another backend's spec may
      // name a model this build does not know).
      if (!f.parsed) {
        const SceneFacts g = scene_facts(source, r);
        if (g.parsed) f = g;
      }
      const bool paper = is_reference_configuration(run.backend, run.contact_model);
      if (!(f.restitution == f.restitution) || paper) {
        const SceneFacts g = scene_facts(source, r);
        if (g.restitution == g.restitution) f.restitution = g.restitution;
      }
    }
    run.point = pit->second;

    auto key = std::make_tuple(run.config, run.point, run.seed);
    if (auto s = seen.find(key); s != seen.end()) {
      std::string why = "duplicate of " + s->second.string() + " (same configuration, scene point and seed)";
      // The same run measured more: with the same final state its extra blocks are the kept run's own.
      json& kept = rs.runs[seen_run[key]].result;
      if (r.contains("final_state_hash") && kept.contains("final_state_hash") &&
          r["final_state_hash"] == kept["final_state_hash"] && r.contains("observables") && r["observables"].is_object() &&
          kept.contains("observables") && kept["observables"].is_object()) {
        std::string added;
        for (const auto& [name, block] : r["observables"].items())
          if (!kept["observables"].contains(name)) {
            kept["observables"][name] = block;
            added += (added.empty() ? "" : ", ") + name;
          }
        if (!added.empty()) why += "; its " + added + " added to that run (the same final_state_hash)";
      }
      rs.skipped.push_back({f, why});
      continue;
    }
    seen[key] = f;
    seen_run[key] = rs.runs.size();
    run.result = std::move(r);
    rs.runs.push_back(std::move(run));
  }

  // Order: the reference configuration first, then by label; points by their physical parameters.
  std::vector<int> corder(configs.size());
  for (std::size_t i = 0; i < corder.size(); ++i) corder[i] = static_cast<int>(i);
  auto is_ref = [&](int i) {
    return is_reference_configuration(configs[static_cast<std::size_t>(i)].backend, configs[static_cast<std::size_t>(i)].contact_model);
  };
  std::sort(corder.begin(), corder.end(), [&](int a, int b) {
    const auto& A = configs[static_cast<std::size_t>(a)];
    const auto& B = configs[static_cast<std::size_t>(b)];
    // Among several variants of the reference configuration the one without backend settings is the reference.
    return std::make_tuple(!is_ref(a), A.key.back() != '|', A.label) < std::make_tuple(!is_ref(b), B.key.back() != '|', B.label);
  });
  std::vector<int> pord(points.size());
  for (std::size_t i = 0; i < pord.size(); ++i) pord[i] = static_cast<int>(i);
  std::sort(pord.begin(), pord.end(), [&](int a, int b) {
    const SceneFacts& A = points[static_cast<std::size_t>(a)].facts;
    const SceneFacts& B = points[static_cast<std::size_t>(b)].facts;
    auto k = [](const SceneFacts& f, const std::string& key) {
      return std::make_tuple(sort_key(f.W_over_d), sort_key(f.H_nominal_over_d), sort_key(f.a_over_d),
                             sort_key(f.frequency_hz), sort_key(f.mu_pw), sort_key(f.mu_pp), sort_key(f.restitution), key);
    };
    return k(A, points[static_cast<std::size_t>(a)].key) < k(B, points[static_cast<std::size_t>(b)].key);
  });
  std::vector<int> cnew(configs.size()), pnew(points.size());
  for (std::size_t i = 0; i < corder.size(); ++i) {
    cnew[static_cast<std::size_t>(corder[i])] = static_cast<int>(i);
    rs.configs.push_back(configs[static_cast<std::size_t>(corder[i])]);
  }
  for (std::size_t i = 0; i < pord.size(); ++i) {
    pnew[static_cast<std::size_t>(pord[i])] = static_cast<int>(i);
    rs.points.push_back(points[static_cast<std::size_t>(pord[i])]);
    rs.points.back().name = "P" + std::to_string(i + 1);
  }
  if (!rs.configs.empty() && is_reference_configuration(rs.configs[0].backend, rs.configs[0].contact_model)) {
    rs.configs[0].reference = true;
    rs.reference = 0;
  }
  std::vector<json> specs;
  for (const auto& p : rs.points) specs.push_back(p.spec);
  auto diff = differing_leaves(specs);
  for (std::size_t i = 0; i < rs.points.size(); ++i) rs.points[i].differing = diff[i];

  for (std::size_t i = 0; i < rs.runs.size(); ++i) {
    auto& run = rs.runs[i];
    run.config = cnew[static_cast<std::size_t>(run.config)];
    run.point = pnew[static_cast<std::size_t>(run.point)];
    rs.add_cell(run.config, run.point, static_cast<int>(i));
  }
  for (int c = 0; c < static_cast<int>(rs.configs.size()); ++c)
    for (int p = 0; p < static_cast<int>(rs.points.size()); ++p) {
      auto& v = rs.cell(c, p);
      std::sort(v.begin(), v.end(), [&](int a, int b) {
        const auto& A = rs.runs[static_cast<std::size_t>(a)].seed;
        const auto& B = rs.runs[static_cast<std::size_t>(b)].seed;
        return std::make_pair(A.size(), A) < std::make_pair(B.size(), B);  // numeric order for numbers
      });
    }
  return rs;
}

}  // namespace shaker::report
