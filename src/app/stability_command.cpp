#include "app/stability_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>  // hardware_concurrency

#include "app/backend_table.h"
#include "app/cli.h"
#include "report/markdown_tables.h"
#include "report/stability_map.h"
#include "app/stability_spec.h"
#include "app/stability_verdict.h"
#include "report/atomic_write.h"
#include "run/run.h"
#include "scene/scene_json.h"
#include "util/build_info.h"
#include "util/run_jobs.h"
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
      halves.push_back(run_case_spec(half_step_spec(spec, c.backend, run.result.value("dt_s", 0.0),
                                                    run.result.value("steps_per_cycle", 0L)),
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

std::string clock(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%d:%02d", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return b;
}

}  // namespace

int command_stability(const StabilityArgs& a) {
  StabilitySpec spec = parse_stability_spec(load_json_file(a.spec));
  std::vector<StabilityCase> cases;
  if (a.only.empty()) {
    cases = spec.cases;
  } else {
    std::set<std::string> want;
    std::stringstream ss(a.only);
    for (std::string n; std::getline(ss, n, ',');) want.insert(n);
    for (const auto& c : spec.cases)
      if (want.erase(c.name)) cases.push_back(c);
    if (!want.empty()) throw SpecError("--only", "no case named \"" + *want.begin() + "\" in " + a.spec);
  }
  // Every case must at least parse (refusals by the time-step check are results, not input errors).
  for (const auto& c : cases) {
    try {
      (void)parse_scene(c.spec);
    } catch (const SpecError& e) {
      throw SpecError("case " + c.name + " " + e.path(), std::string(e.what()).substr(e.path().size() + 2));
    }
  }
  if (a.dry_run) {
    for (const auto& c : cases)
      std::cout << c.name << "\t" << c.backend << "\t" << c.axis << "\t" << c.value << (c.allow_unstable ? "\t(allow_unstable)" : "")
                << (c.half_step ? "" : "\t(no half-step rerun)")
                << (c.replicates > 1 ? "\t(" + std::to_string(c.replicates) + " seeds)" : std::string()) << "\n";
    std::cout << cases.size() << " case(s)\n";
    return kExitOk;
  }

  const fs::path out = a.out;
  fs::create_directories(out);
  std::vector<nlohmann::json> records(cases.size());
  std::size_t done = 0;
  std::mutex print;
  const bool show = !a.quiet && isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  int jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = std::min<int>(jobs, static_cast<int>(cases.size()));

  run_jobs(cases.size(), jobs, [&](std::size_t i) {
    records[i] = case_record(cases[i], out / cases[i].name);
    std::lock_guard<std::mutex> lock(print);
    ++done;
    if (show) {
      double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      double eta = el / static_cast<double>(done) * static_cast<double>(cases.size() - done);
      std::cerr << "[" << done << "/" << cases.size() << "] " << cases[i].name << ": "
                << records[i]["verdict"]["class"].get<std::string>() << "  (elapsed " << clock(el) << ", ETA " << clock(eta)
                << ")\n";
    }
  });

  nlohmann::json list = nlohmann::json::array();
  for (auto& r : records) list.push_back(r);
  nlohmann::json counts = report::stability_counts(list);
  nlohmann::json doc = {{"description", spec.description}, {"spec", a.spec}, {"counts", counts}, {"cases", list},
                        {"host", host_info()}, {"version", git_describe()}};
  // Partial runs (--only) write their summary under another name, so that the full map is never
  // overwritten by a subset.
  const std::string stem = a.only.empty() ? "stability" : "stability_subset";
  write_file_atomic(out / (stem + ".json"), doc.dump(1));
  write_file_atomic(out / (stem + ".csv"), report::stability_csv(list));
  write_file_atomic(out / (stem + ".md"), "# Stability map\n\n" + report::stability_counts_text(list) + ".\n\n" +
                                              report::markdown_table(report::stability_table(list)));
  write_file_atomic(out / (stem + "_map.svg"), report::stability_map_svg(list));
  std::cout << "stability: " << report::stability_counts_text(list) << " -> " << (out / (stem + ".md")).string() << "\n";
  return kExitOk;
}

}  // namespace shaker
