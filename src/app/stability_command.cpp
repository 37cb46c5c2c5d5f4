#include "app/stability_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>

#include "app/cli.h"
#include "report/markdown_tables.h"
#include "report/stability_map.h"
#include "scene/scene_json.h"
#include "study/stability/case_runner.h"
#include "study/stability/stability_spec.h"
#include "util/atomic_write.h"
#include "util/build_info.h"
#include "util/host_info.h"
#include "util/run_jobs.h"
#include "util/spec_error.h"
#include "util/usable_cores.h"

namespace shaker {

namespace fs = std::filesystem;

namespace {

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
  int jobs = a.jobs > 0 ? a.jobs : usable_cores();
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
