#include "report/work_precision_runs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "report/point_values.h"

namespace shaker::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

/// "t_c/10" for a fraction 0.1 of the contact time, "0.3 t_c" when 1/fraction is not a whole number.
std::string fraction_text(double f) {
  const double n = 1 / f;
  if (std::abs(n - std::round(n)) < 1e-6 * n) return "t_c/" + num(std::round(n));
  return num(f) + " t_c";
}

std::string leaf(const json& v) { return v.is_number() ? num(v.get<double>()) : v.is_string() ? v.get<std::string>() : v.dump(); }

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
      w.time_source = "bench" + (std::isfinite(w.load_average) ? " (load " + num(std::round(w.load_average * 100) / 100) + ")" : "");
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

void classify_native(WpRun& w, const json& src) {
  const json ts = src.contains("time_step") ? src["time_step"] : json();
  const bool settings = src.contains("native") && src["native"].is_object() && !src["native"].empty();
  w.fraction = ts.is_object() ? number_at(ts, "/fraction_of_contact_time") : kNaN;
  if (w.rec->contact_model != "paper_linear") {
    w.knob = "contact model";
    w.value = w.rec->contact_model;
  } else if (settings) {
    w.knob = "native settings";
    for (const auto& [k, v] : src["native"].items()) w.value += (w.value.empty() ? "" : ", ") + k + "=" + leaf(v);
  } else if (w.fraction > 0) {
    w.ladder = true;
    w.knob = "dt";
    w.value = fraction_text(w.fraction);
  } else {
    w.knob = "time_step";
    w.value = ts.is_null() ? "(default)" : ts.dump();
  }
  if (w.fraction > 0 && !w.ladder) w.value += " at " + fraction_text(w.fraction);
  w.short_label = w.value;
}

void classify_box2d(WpRun& w, const json& src) {
  const json blk = src.contains("box2d") && src["box2d"].is_object() ? src["box2d"] : json::object();
  json other = blk;
  other.erase("steps_per_cycle");
  if (other.empty()) {
    w.ladder = true;
    w.knob = "steps per cycle";
    w.value = std::isfinite(w.steps_per_cycle) ? num(w.steps_per_cycle) : blk.contains("steps_per_cycle") ? leaf(blk["steps_per_cycle"]) : "?";
    w.short_label = w.value;
    return;
  }
  if (other.size() == 2 && other.contains("velocity_iterations") && other.contains("position_iterations")) {
    w.knob = "iterations (velocity/position)";
    w.value = leaf(other["velocity_iterations"]) + "/" + leaf(other["position_iterations"]);
    w.short_label = "it " + w.value;
  } else if (other.size() == 1 && other.contains("restitution_threshold")) {
    w.knob = "restitution threshold [m/s]";
    w.value = leaf(other["restitution_threshold"]);
    w.short_label = "thr " + w.value;
  } else if (other.size() == 1 && other.contains("length_unit")) {
    w.knob = "length unit [m]";
    w.value = leaf(other["length_unit"]);
    w.short_label = "unit " + w.value;
  } else {
    w.knob = "box2d settings";
    for (const auto& [k, v] : other.items()) w.value += (w.value.empty() ? "" : ", ") + k + "=" + leaf(v);
    w.short_label = w.value;
  }
  if (blk.contains("steps_per_cycle")) w.value += " at " + leaf(blk["steps_per_cycle"]) + " steps/cycle";
}

/// Ladder coarse to fine (native: falling dt fraction; Box2D: rising steps per cycle), then seed;
/// the reference is the finest setting's lowest seed and the replicate its next seed.
void pick(WpBackend& b, const std::vector<WpRun>& runs, bool native) {
  auto fine = [&](int i) { return native ? -runs[static_cast<std::size_t>(i)].fraction : runs[static_cast<std::size_t>(i)].steps_per_cycle; };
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
    if (w.backend == "native") classify_native(w, src);
    else if (w.backend == "box2d") classify_box2d(w, src);
    else {
      w.knob = "backend";
      w.value = w.backend;
    }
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
    WpBackend* b = w.backend == "native" ? &set.native : w.backend == "box2d" ? &set.box2d : nullptr;
    if (!b) continue;
    (w.ladder ? b->ladder : b->knobs).push_back(static_cast<int>(i));
  }
  pick(set.native, set.runs, true);
  pick(set.box2d, set.runs, false);
  return set;
}

}  // namespace shaker::report
