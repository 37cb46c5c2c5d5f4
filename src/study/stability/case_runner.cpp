// Runs the stability study's cases (docs/stability.md): each seed replicate of a case and its
// half-step rerun, resumable from what a directory already holds, and their verdict record.

#include "study/stability/case_runner.h"

#include <optional>

#include "backends/backend_table.h"
#include "run/run.h"
#include "scene/scene_json.h"
#include "study/stability/stability_verdict.h"
#include "util/atomic_write.h"
#include "util/spec_error.h"

namespace shaker {

namespace fs = std::filesystem;

namespace {

/// A run of a case as stored by run_case_spec (refused.json, or result.json), for reclassifying.
std::optional<CaseRun> load_case_run(const fs::path& dir) {
  CaseRun r;
  if (fs::exists(dir / "refused.json")) {
    nlohmann::json j = load_json_file((dir / "refused.json").string());
    r.refused = true;
    r.error_path = j.value("path", ""), r.error_message = j.value("message", "");
    return r;
  }
  if (!fs::exists(dir / "result.json")) return std::nullopt;
  r.result = load_json_file((dir / "result.json").string());
  return r;
}

/// One run of a scene spec into dir; a SpecError (bad or refused scene) is a result, not an abort.
/// A run already stored in dir for the same input (input.json, or a result.json whose source spec
/// matches, from before input.json was written) is read back, not rerun: a case that gains seed
/// replicates reruns only the new seeds.
CaseRun run_case_spec(const nlohmann::json& spec, bool allow_unstable, const fs::path& dir) {
  const nlohmann::json input = {{"spec", spec}, {"allow_unstable", allow_unstable}};
  if (auto stored = load_case_run(dir)) {
    bool same = false;
    if (fs::exists(dir / "input.json")) same = load_json_file((dir / "input.json").string()) == input;
    else same = !stored->refused && stored->result.contains("spec") && stored->result["spec"].value("source", nlohmann::json()) == spec;
    if (same) return *stored;
  }
  CaseRun out;
  fs::create_directories(dir);
  fs::remove(dir / "refused.json");
  try {
    Scene s = parse_scene(spec);
    s.allow_unstable = allow_unstable;  // creating the backend runs its time-step check
    RunOptions opt;
    opt.quiet = true;
    opt.out_dir = dir;
    out.result = run_scene(s, find_backend(s.backend, "/backend"), opt).result;
  } catch (const SpecError& e) {
    out.refused = true;
    out.error_path = e.path();
    out.error_message = std::string(e.what()).substr(e.path().size() + 2);
    fs::remove(dir / "result.json");
    write_file_atomic(dir / "refused.json", nlohmann::json{{"path", out.error_path}, {"message", out.error_message}}.dump(1));
  }
  write_file_atomic(dir / "input.json", input.dump(1));
  return out;
}

bool has_verdict(const fs::path& file, const nlohmann::json& definition, nlohmann::json& record) {
  if (!fs::exists(file)) return false;
  try {
    record = load_json_file(file.string());
    return record.value("case", nlohmann::json()) == definition;
  } catch (const std::exception&) {
    return false;
  }
}

/// Where seed replicate k of a case keeps its run and its half-step rerun.
fs::path replicate_dir(const fs::path& dir, int k) { return k == 0 ? dir : dir / ("seed+" + std::to_string(k)); }

bool ran_to_end(const CaseRun& r) { return !r.refused && r.result.is_object() && r.result.value("status", "") != "unstable"; }

/// The case's verdict record: the stored one (reclassified from the stored runs if the classifier
/// changed), or the case's runs (each seed replicate and its half-step rerun; stored runs of the
/// same input are reused) and their verdict.
}  // namespace

nlohmann::json case_record(const StabilityCase& c, const fs::path& dir) {
  const nlohmann::json def = c.to_json();
  nlohmann::json record;
  if (has_verdict(dir / "verdict.json", def, record)) {
    if (record.value("classifier", 0) != kClassifierVersion) {
      std::vector<CaseRun> runs, halves;
      for (int k = 0; k < c.replicates; ++k) {
        if (auto r = load_case_run(replicate_dir(dir, k) / "run")) runs.push_back(*r);
        else break;
        if (auto h = load_case_run(replicate_dir(dir, k) / "half_step")) halves.push_back(*h);
      }
      if (!runs.empty()) {
        record["verdict"] = classify_case(runs, halves).to_json();
        record["classifier"] = kClassifierVersion;
        write_file_atomic(dir / "verdict.json", record.dump(1));
      }
    }
    return record;
  }
  fs::create_directories(dir);
  std::vector<CaseRun> runs, halves;
  double wall = 0;
  for (int k = 0; k < c.replicates; ++k) {
    const fs::path d = replicate_dir(dir, k);
    const nlohmann::json spec = replicate_spec(c.spec, k);
    runs.push_back(run_case_spec(spec, c.allow_unstable, d / "run"));
    const CaseRun& run = runs.back();
    wall += run.result.is_object() ? run.result.value("wall_time_s", 0.0) : 0.0;
    if (!ran_to_end(run)) break;  // refused or stopped: the case's class, no further seed needed
    if (c.half_step) {
      halves.push_back(run_case_spec(find_backend(c.backend, "/backend")
                                         .half_step(spec, run.result.value("dt_s", 0.0), run.result.value("steps_per_cycle", 0L)),
                                     c.allow_unstable, d / "half_step"));
      wall += halves.back().result.is_object() ? halves.back().result.value("wall_time_s", 0.0) : 0.0;
    }
  }
  StabilityVerdict v = classify_case(runs, halves);
  const nlohmann::json first = runs[0].result.is_object() ? runs[0].result : nlohmann::json::object();
  record = {{"case", def},
            {"verdict", v.to_json()},
            {"particles", first.value("particles", 0)},
            {"dt_s", first.value("dt_s", 0.0)},
            {"steps_per_cycle", first.value("steps_per_cycle", 0L)},
            {"wall_time_s", wall},  // the runs' own times, summed (reused runs count their stored time)
            {"classifier", kClassifierVersion}};
  write_file_atomic(dir / "verdict.json", record.dump(1));
  return record;
}

}  // namespace shaker
