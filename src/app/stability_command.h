#pragma once
// `shaker stability SPEC --out DIR`: the stability map. Runs every case of the
// stability spec (and its half-step rerun), classifies it with stability_verdict.h, and writes
// DIR/<case>/{run,half_step}/result.json, DIR/<case>/verdict.json, and DIR/stability.{json,csv,md}
// plus DIR/stability_map.svg. A case with a verdict.json for the same definition is not rerun.

#include <string>

namespace shaker {

struct StabilityArgs {
  std::string spec = "experiments/stability.json";
  std::string out = "out/stability";
  std::string only;   ///< comma-separated case names (empty: all)
  int jobs = 0;       ///< 0: all cores
  bool dry_run = false, quiet = false;
};

int command_stability(const StabilityArgs&);

}  // namespace shaker
