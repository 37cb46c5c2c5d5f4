#include "study/work_precision/runs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "backends/backend_table.h"
#include "results/point_values.h"
#include "scene/reference_configuration.h"
#include "util/number_format.h"

namespace shaker::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// The bed of a run: its scene point without the time step (the knob of the native ladder; Box2D
/// ignores it), so every setting of one bed meets at one key.
json scene_of(const RunRecord& r) {
  const json src = r.result.contains("/spec/source"_json_pointer) ? r.result["/spec/source"_json_pointer] : json::object();
  json s = point_spec_of(src, r.result);
  s.erase("time_step");
  return s;
}

bool seed_less(const std::string& a, const std::string& b) { return std::make_pair(a.size(), a) < std::make_pair(b.size(), b); }

/// Reads bench_times.json (`shaker bench --work-precision`) once per directory.
class BenchTimes {
 public:
  explicit BenchTimes(std::vector<std::string>& notes) : notes_(notes) {}
  /// The entry for a run directory: the file in the nearest ancestor named work_precision, else in the
  /// run directory's parent, keyed by the run directory relative to the file's directory.
  const json* entry(const fs::path& run_dir) {
    std::vector<fs::path> dirs;
    for (fs::path p = run_dir.parent_path(); !p.empty(); p = p.parent_path()) {
      if (p.filename() == "work_precision") {
        dirs.push_back(p);
        break;
      }
      if (p == p.parent_path()) break;
    }
    dirs.push_back(run_dir.parent_path());
    for (const auto& d : dirs) {
      const json& f = file(d);
      const std::string key = run_dir.lexically_relative(d).generic_string();
      if (f.contains("points") && f["points"].is_object() && f["points"].contains(key) && f["points"][key].is_object())
        return &f["points"][key];
    }
    return nullptr;
  }

 private:
  const json& file(const fs::path& dir) {
    auto it = cache_.find(dir.string());
    if (it != cache_.end()) return it->second;
    json j = json::object();
    const fs::path f = dir / "bench_times.json";
    std::error_code ec;
    if (fs::exists(f, ec)) {
      try {
        std::ifstream in(f);
        j = json::parse(in);
      } catch (const std::exception& e) {
        notes_.push_back("`" + f.string() + "` is not readable JSON (" + e.what() + "): run wall times used instead.");
        j = json::object();
      }
    }
    return cache_.emplace(dir.string(), std::move(j)).first->second;
  }
  std::vector<std::string>& notes_;
  std::map<std::string, json> cache_;
};

void set_time(WpRun& w, BenchTimes& bench, std::vector<std::string>& notes) {
  const json& r = w.rec->result;
  if (const json* e = bench.entry(w.rec->dir())) {
    const double s = number_at(*e, "/s_per_simulated_cycle"), spc = number_at(*e, "/steps_per_cycle");
    const bool spc_ok = !std::isfinite(spc) || !std::isfinite(w.steps_per_cycle) || std::abs(spc - w.steps_per_cycle) < 0.5;
    if (s > 0 && spc_ok) {
      w.s_per_cycle = s;
      w.load_average = number_at(*e, "/load_average/0");
      w.time_source = "bench" + (std::isfinite(w.load_average) ? " (load " + format_number(std::round(w.load_average * 100) / 100) + ")" : "");
      return;
    }
    notes.push_back("bench_times.json entry of `" + w.rec->dir().string() + "` not used (" +
                    (!spc_ok ? std::string("its steps per cycle differ from the run's")
                     : e->contains("failed") && (*e)["failed"].is_string() ? (*e)["failed"].get<std::string>()
                                                                           : std::string("no s_per_simulated_cycle")) +
                    "): run wall time used.");
  }
  const double wall = number_at(r, "/wall_time_s"), steps = number_at(r, "/steps");
  if (wall > 0 && steps > 0 && w.steps_per_cycle > 0) {
    w.s_per_cycle = wall / steps * w.steps_per_cycle;
    w.time_source = "run wall time (loaded machine)";
  } else {
    w.time_source = "n/a";
  }
}

/// The run's accuracy setting, as its backend's table row reads the source spec.
void classify(WpRun& w, const json& src) {
  const BackendEntry* entry = nullptr;
  for (const auto& e : backend_table())
    if (e.name == w.backend) entry = &e;
  if (!entry) {
    w.knob = "backend";
    w.value = w.backend;
    return;
  }
  const AccuracySetting a = entry->accuracy_setting(src, w.rec->contact_model, w.steps_per_cycle);
  w.knob = a.knob, w.value = a.value, w.short_label = a.short_label;
  w.ladder = a.ladder;
  w.fineness = a.fineness;
  if (a.fraction > 0) w.fraction = a.fraction;
  // Compared: the reference configuration's backend against its own finest setting, a rigid one
  // also against its own finest and against the reference's (the model gap).
  w.role = entry->name == kReferenceBackend ? WpRole::Reference : entry->rigid ? WpRole::Rigid : WpRole::Listed;
}

/// Ladder coarse to fine (AccuracySetting::fineness: native a falling dt fraction, Box2D rising
/// steps per cycle), then seed; the reference is the finest setting's lowest seed and the replicate
/// its next seed.
void pick(WpBackend& b, const std::vector<WpRun>& runs) {
  auto fine = [&](int i) { return runs[static_cast<std::size_t>(i)].fineness; };
  std::stable_sort(b.ladder.begin(), b.ladder.end(), [&](int x, int y) {
    if (fine(x) != fine(y)) return fine(x) < fine(y);
    return seed_less(runs[static_cast<std::size_t>(x)].rec->seed, runs[static_cast<std::size_t>(y)].rec->seed);
  });
  if (b.ladder.empty()) return;
  const double finest = fine(b.ladder.back());
  for (int i : b.ladder)
    if (fine(i) == finest) {
      if (b.reference < 0) b.reference = i;
      else if (b.replicate < 0) b.replicate = i;
    }
}

}  // namespace

bool WpBackend::is_ref_seed(const std::vector<WpRun>& runs, int i) const {
  return reference >= 0 && runs[static_cast<std::size_t>(i)].rec->seed == runs[static_cast<std::size_t>(reference)].rec->seed;
}

WpSet work_precision_runs(const ResultSet& rs) {
  WpSet set;
  BenchTimes bench(set.notes);
  std::map<std::string, int> scene_count;
  std::vector<json> scenes;
  for (const auto& r : rs.work_precision) {
    WpRun w;
    w.rec = &r;
    w.backend = r.backend;
    w.steps_per_cycle = number_at(r.result, "/steps_per_cycle");
    w.dt_s = number_at(r.result, "/dt_s");
    const json src = r.result.contains("/spec/source"_json_pointer) ? r.result["/spec/source"_json_pointer] : json::object();
    classify(w, src);
    set_time(w, bench, set.notes);
    scenes.push_back(scene_of(r));
    ++scene_count[scenes.back().dump()];
    set.runs.push_back(std::move(w));
  }
  // The section's bed: the one most runs share (first in path order on a tie); others are listed only.
  std::string main_key;
  int most = 0;
  for (const auto& s : scenes)
    if (scene_count[s.dump()] > most) most = scene_count[s.dump()], main_key = s.dump();
  for (std::size_t i = 0; i < set.runs.size(); ++i) {
    WpRun& w = set.runs[i];
    if (scenes[i].dump() != main_key) {
      w.same_scene = false;
      w.scene_diff = differing_leaves({json::parse(main_key), scenes[i]})[1];
      continue;
    }
    WpBackend* b = w.role == WpRole::Reference ? &set.reference : w.role == WpRole::Rigid ? &set.rigid : nullptr;
    if (!b) continue;
    (w.ladder ? b->ladder : b->knobs).push_back(static_cast<int>(i));
  }
  pick(set.reference, set.runs);
  pick(set.rigid, set.runs);
  return set;
}

}  // namespace shaker::report
