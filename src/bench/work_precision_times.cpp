#include "bench/work_precision_times.h"

#include <algorithm>
#include <ctime>

#include "bench/bed_bench.h"
#include "util/atomic_write.h"
#include "scene/scene_json.h"
#include "util/numerical_error.h"
#include "util/spec_error.h"

namespace shaker {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::vector<fs::path> result_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() != "result.json") continue;
    const std::string rel = e.path().lexically_relative(dir).generic_string();
    if (rel.rfind("report/", 0) == 0 || rel.find("/report/") != std::string::npos) continue;
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

/// True when the file already has a usable time for the point at this many steps per cycle.
bool already_timed(const json& doc, const std::string& rel, const json& spc) {
  if (!doc.contains("points") || !doc["points"].contains(rel)) return false;
  const json& old = doc["points"][rel];
  const double s = old.value("s_per_simulated_cycle", 0.0);
  return s != 0 && old.contains("steps_per_cycle") && old["steps_per_cycle"] == spc;
}

const BackendEntry* backend_named(const std::vector<BackendEntry>& backends, const std::string& name) {
  for (const auto& b : backends)
    if (b.name == name) return &b;
  return nullptr;
}

/// The point's bench entry, or an error message when it cannot be timed.
json time_point(const json& result, const std::string& rel, const std::vector<BackendEntry>& backends,
                const WorkPrecisionTimesOptions& o, std::string& error) {
  // spec.source without the sweep keys, which describe a family, not a run.
  json src = result.contains("spec") ? result["spec"].value("source", json::object()) : json::object();
  src.erase("sweep");
  src.erase("seeds");
  const std::string name = result.value("backend", std::string("native"));
  const BackendEntry* entry = backend_named(backends, name);
  if (!entry) {
    error = "unknown backend \"" + name + "\"";
    return {};
  }
  try {
    Scene scene = parse_scene(src);
    scene.allow_unstable = true;  // the study times Box2D past its step guard on purpose (its coarse points)
    BedBench bed(scene, *entry, 1);
    std::vector<CycleTiming> bare, observed;
    for (int k = 0; k < o.repeats; ++k) {
      bare.push_back(bed.time_cycles(o.cycles, false));
      observed.push_back(bed.time_cycles(o.cycles, true));
    }
    json b = bench_figures(bed, bare, observed, o.cycles, rel + "/result.json#/spec/source");
    json e = {{"backend", b["backend"]},
              {"s_per_simulated_cycle", b["s_per_simulated_cycle"]},
              {"steps_per_cycle", b["steps_per_cycle"]},
              {"dt_s", b["dt_s"]},
              {"particles", b["particles"]},
              {"cycles_per_repeat", o.cycles},
              {"repeats", o.repeats},
              {"load_average", b["host"].value("load_average", json())},
              {"measured_at", utc_now()},
              {"bench", b}};
    // A bed under gravity always has contacts: none means the backend stopped stepping. The report
    // then uses the run's wall time.
    if (!(b.value("contacts_per_particle_step", 0.0) > 0 && b.value("s_per_simulated_cycle", 0.0) > 0)) {
      e.erase("s_per_simulated_cycle");
      e["failed"] = "bench measured no contacts (the backend stopped stepping?)";
    }
    return e;
  } catch (const SpecError& x) {
    error = std::string("its spec is refused: ") + x.what();
  } catch (const NumericalError& x) {
    error = std::string("a guard stopped the bench: ") + x.what();
  }
  return {};
}

}  // namespace

WorkPrecisionTimesOutcome write_work_precision_times(const fs::path& dir, const std::vector<BackendEntry>& backends,
                                                     const WorkPrecisionTimesOptions& o) {
  if (!fs::is_directory(dir)) throw SpecError("--work-precision", "no directory " + dir.string());
  auto log = [&](const std::string& line) {
    if (o.log) o.log(line);
  };
  WorkPrecisionTimesOutcome out;
  out.file = dir / "bench_times.json";
  json doc = fs::exists(out.file) ? load_json_file(out.file.string()) : json::object();
  if (!doc.contains("points") || !doc["points"].is_object()) doc["points"] = json::object();
  doc["generator"] = "shaker bench --work-precision";
  doc["definition"] = "docs/work_precision.md, Bed-level work-precision (work axis)";
  for (const fs::path& file : result_files(dir)) {
    const std::string rel = file.parent_path().lexically_relative(dir).generic_string();
    const json result = load_json_file(file.string());
    const json spc = result.value("steps_per_cycle", json());
    if (!o.force && already_timed(doc, rel, spc)) {
      log(rel + ": already timed (--force to redo)");
      ++out.kept;
      continue;
    }
    const std::string status = result.value("status", std::string());
    if (status != "ok" && status != "suspect" && status != "unsettled") {
      log(rel + ": status '" + status + "', skipped");
      ++out.skipped;
      continue;
    }
    log("== " + rel + " (" + result.value("backend", std::string("native")) + ", " + spc.dump() + " steps/cycle)");
    std::string error;
    json entry = time_point(result, rel, backends, o, error);
    if (entry.is_null()) {
      log(rel + ": not timed (" + error + ")");
      ++out.skipped;
      continue;
    }
    if (entry.contains("failed")) log(rel + ": " + entry["failed"].get<std::string>() + "; not used");
    doc["points"][rel] = entry;
    write_file_atomic(out.file, doc.dump(1) + "\n");
    ++out.benched;
  }
  return out;
}

}  // namespace shaker
