// libFuzzer target of the spec path: bytes -> strict JSON -> sweep expansion -> scene -> every
// backend's checks and plan (what `shaker validate` does). A malformed or refused spec must end in
// a parse error or a SpecError; any other exception, a crash or a sanitizer report is a bug.
// Built by scripts/fuzz.sh (clang, -fsanitize=fuzzer,address,undefined,float-cast-overflow).

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "backends/backend_table.h"
#include "run/sweep.h"
#include "scene/scene_json.h"
#include "scene/strict_json.h"
#include "util/spec_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shaker;
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json spec;
  try {
    spec = parse_strict_json(text, "fuzz");
  } catch (const nlohmann::json::parse_error&) {
    return 0;  // malformed JSON: load_json_file turns it into a SpecError with line and column
  } catch (const SpecError&) {
    return 0;
  }
  try {
    const std::vector<SweepPoint> points = expand_sweep(spec, "");
    const std::size_t n = points.size() < 4 ? points.size() : 4;  // a sweep's first points: its axes vary the rest
    for (std::size_t i = 0; i < n; ++i) {
      Scene s;
      try {
        s = parse_scene(points[i].spec);
      } catch (const SpecError&) {
        continue;
      }
      for (const BackendEntry& b : backend_table()) {
        try {
          b.check_scene(s);
          (void)b.describe(s);
          (void)b.ignored_fields(s);
        } catch (const SpecError&) {
        }
      }
    }
  } catch (const SpecError&) {
  }
  return 0;
}
