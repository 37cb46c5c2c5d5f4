// `shaker precision`: the contact-level part of the work-precision study. For each backend, each
// closed-form contact case (contact_precision.h) at each dt of the ladder: the measured values, the
// closed form, the relative error and the wall time (min over --repeat runs, step() only); then per
// backend the cheapest setting at which the normal-pair restitution error is below 1e-2 and 1e-3.
// Writes DIR/contact_precision.csv atomically; prints Markdown (or JSON with --json).

#include "app/precision_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "backends/backend_table.h"
#include "app/cli.h"
#include "study/precision/contact_precision.h"
#include "study/precision/precision_outputs.h"
#include "util/atomic_write.h"
#include "run/run.h"
#include "util/build_info.h"
#include "util/host_info.h"
#include "util/spec_error.h"

namespace shaker {

namespace {

using nlohmann::json;

}  // namespace

int command_precision(const PrecisionArgs& a) {
  if (a.repeat < 1) throw SpecError("--repeat", "must be >= 1, got " + std::to_string(a.repeat));
  std::vector<const BackendEntry*> backends;
  if (a.backend.empty())
    for (const auto& b : backend_table()) backends.push_back(&b);
  else
    backends.push_back(&find_backend(a.backend, "--backend"));
  if (a.out.empty()) throw SpecError("--out", "must not be empty");

  PrecisionOptions opt;
  opt.repeat = a.repeat;
  std::vector<PrecisionRow> rows;
  json settings = json::object();
  for (const BackendEntry* b : backends) {
    settings[b->name] = precision_backend_settings(*b);
    for (const auto& c : precision_cases())
      for (double f : opt.fractions) rows.push_back(run_precision_case(*b, c, f, opt));
  }
  std::vector<TimeToError> tte;
  for (const BackendEntry* b : backends)
    for (double eps : kPrecisionEpsilons) tte.push_back(time_to_error(rows, b->name, eps));

  const std::filesystem::path dir(a.out);
  std::filesystem::create_directories(dir);
  const std::filesystem::path csv = dir / "contact_precision.csv";
  write_file_atomic(csv, precision_csv(rows, tte));

  const json closed = precision_closed_forms();
  if (a.json) {
    json out = {{"rows", precision_rows_json(rows)},
                {"time_to_error", time_to_error_json(tte)},
                {"closed_forms", closed},
                {"backend_settings", settings},
                {"repeat", a.repeat},
                {"phases", opt.phases},
                {"wall_time", "min over the repeats of the summed step() time of all onset phases (steady_clock)"},
                {"csv", csv.string()},
                {"host", host_info()},
                {"build", SHAKER_BUILD_FLAGS},
                {"version", git_describe()}};
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << precision_markdown(rows, tte, closed, settings, csv, a.repeat, opt.phases);
  json host = host_info();
  std::printf("Load average %s (timings under load), build: %s\n",
              host.value("load_average", json::array()).dump().c_str(), SHAKER_BUILD_FLAGS);
  return kExitOk;
}

}  // namespace shaker
