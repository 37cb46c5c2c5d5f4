#pragma once
// A/B timing against another shaker binary: that binary's `bench --json` run as a subprocess on
// the same scene (written to a temporary spec file), so rounds of this process's timing and the
// other binary's can alternate. Any binary that has `shaker bench SPEC --json` works, old ones too.

#include <string>

#include <nlohmann/json.hpp>

namespace shaker {

struct OtherBinaryBench {
  std::string binary, backend;
  int threads = 1, cycles = 2, repeats = 1;
  bool allow_unstable = false;
};

/// Runs `binary bench SPEC --backend B --threads T --cycles C --repeat K --json` on `spec` and
/// returns its JSON. Throws std::runtime_error when it fails or prints something else.
nlohmann::json bench_other_binary(const OtherBinaryBench& how, const nlohmann::json& spec);

}  // namespace shaker
