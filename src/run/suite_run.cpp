// run_suite (suite.h): the experiments of a tier in one queue, their times, then the report.

#include <cmath>
#include <ctime>
#include <fstream>

#include "run/suite.h"
#include "run/sweep.h"
#include "scene/scene_json.h"
#include "util/spec_error.h"

namespace shaker {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

/// The first three fields of /proc/loadavg ("" where there is none).
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return in ? a + " " + b + " " + c : "";
}

/// The experiment as `shaker run` takes it under this tier and these options.
ExperimentRun plan(const SuiteExperiment& e, const SuiteTier& tier, const SuiteRunOptions& o, const fs::path& out) {
  ExperimentRun r;
  r.name = e.name;
  r.spec = e.spec;
  r.out = out / e.name;
  r.sets = tier.sets;
  if (auto it = e.tier_sets.find(tier.name); it != e.tier_sets.end()) r.sets.insert(r.sets.end(), it->second.begin(), it->second.end());
  r.sets.insert(r.sets.end(), o.sets.begin(), o.sets.end());
  r.backend = o.backend;
  if (r.backend.empty()) {
    auto it = e.tier_backend.find(tier.name);
    if (it != e.tier_backend.end()) r.backend = it->second;
  }
  r.allow_unstable = e.allow_unstable;
  r.quiet = o.quiet || tier.quiet;
  return r;
}

/// The number of points the experiment has under its overrides and backend; SpecError (naming the
/// experiment) for a spec that does not load or expand.
std::size_t point_count(const ExperimentRun& r) {
  try {
    json spec = load_json_file(r.spec.string());
    for (const auto& s : r.sets) apply_override(spec, s);
    return expand_sweep(spec, r.backend).size();
  } catch (const SpecError& e) {
    throw SpecError("experiment " + r.name + " (" + r.spec.string() + ") " + e.path(),
                    std::string(e.what()).substr(e.path().size() + 2));
  }
}

}  // namespace

int run_suite(const Suite& suite, const SuiteRunOptions& o, const SuiteHooks& hooks) {
  const SuiteTier& tier = find_tier(suite, o.tier);
  const std::vector<const SuiteExperiment*> selected = select_experiments(suite, o.only);
  const fs::path out = !o.out.empty() ? o.out : tier.out;
  if (out.empty()) throw SpecError("--out", "give an output directory (the tier \"" + tier.name + "\" names none)");
  auto log = [&](const std::string& line) {
    if (hooks.log) hooks.log(line);
  };
  // Check every experiment before running any: bad input runs nothing.
  std::vector<ExperimentRun> runs;
  for (const SuiteExperiment* e : selected) {
    ExperimentRun r = plan(*e, tier, o, out);
    if (point_count(r) == 0) {
      log(r.name + ": no " + r.backend + " point, skipped");
      continue;
    }
    runs.push_back(std::move(r));
  }
  if (o.dry_run) {
    for (const ExperimentRun& r : runs) hooks.list(r);
    return 0;
  }
  fs::create_directories(out);
  // Appended, not rewritten: the file is a log of every pass over the suite.
  const auto record = [&](const ExperimentRun& r, double seconds) {
    std::ofstream(out / "timings.tsv", std::ios::app)
        << utc_now() << "\t" << r.name << "\t" << (o.backend.empty() ? "all" : o.backend) << "\t" << std::lround(seconds)
        << " s\t" << load_average() << "\n";
  };
  for (const ExperimentRun& r : runs) log("== " + r.name + " (" + r.spec.string() + ") -> " + r.out.string());
  const int worst = hooks.run(runs, [&](std::size_t k, double seconds) { record(runs[k], seconds); });
  if (o.report && hooks.report) {
    std::vector<fs::path> inputs = {out};
    for (const auto& p : tier.report_inputs) {
      if (fs::exists(p))
        inputs.push_back(p);
      else
        log("report input " + p.string() + " does not exist, left out");
    }
    const fs::path report_out = o.out.empty() && !tier.report_out.empty() ? tier.report_out : out / "report";
    hooks.report(inputs, report_out);
  }
  return worst;
}

}  // namespace shaker
