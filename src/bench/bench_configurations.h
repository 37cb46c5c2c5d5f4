#pragma once
// The configurations a `shaker bench` call times: every point of the spec (a sweep is timed point
// by point) x every --variant x thread count x pinned CPU x binary, each with its label and the
// fields that name it in the JSON.

#include <functional>
#include <string>
#include <vector>

#include "bench/bench_rounds.h"

namespace shaker {

struct BenchSelection {
  std::vector<std::string> sets;      ///< --set overrides of the spec
  std::string backend;                ///< --backend (empty: each point's own)
  std::vector<std::string> variants;  ///< --variant "a=1,b=2" (empty: the spec as is)
  std::vector<int> threads{1};
  std::vector<int> cpus;              ///< empty: not pinned
  std::vector<std::string> compare;   ///< other binaries timed in the same rounds
  bool allow_unstable = false;
};

/// The backend table's lookup (the table sits above this layer): name, JSON path or flag -> row.
using FindBackend = std::function<const BackendEntry&(const std::string&, const std::string&)>;

/// Throws SpecError naming the flag or field on a bad variant, backend or scene.
std::vector<BenchConfiguration> bench_configurations(const std::string& file, const BenchSelection& selection,
                                                     const FindBackend& find_backend);

}  // namespace shaker
