// The layers of the source tree (docs/architecture.md) and what each may include: every
// `#include "folder/..."` of every source file is checked against its layer's row, so a lower layer
// that reaches up (the run loop including the report, a backend including the CLI) fails here.

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

/// Layer -> the layers its files may include (besides itself). Bottom to top.
const std::map<std::string, std::set<std::string>>& allowed_includes() {
  static const std::map<std::string, std::set<std::string>> rows = {
      {"util", {}},
      // The scene and the contact laws are one layer: the scene names its contact model, and a
      // contact law is resolved from the scene's materials.
      {"scene", {"util", "contact"}},
      {"contact", {"util", "scene"}},
      {"backend", {"util", "scene", "contact"}},
      {"observe", {"util", "scene", "contact", "backend"}},
      {"run", {"util", "scene", "contact", "backend", "observe"}},
      {"results", {"util", "scene", "contact", "backend", "observe"}},
      {"native_backend", {"util", "scene", "contact", "backend"}},
      {"box2d_backend", {"util", "scene", "contact", "backend"}},
      {"backends", {"util", "scene", "contact", "backend", "native_backend", "box2d_backend"}},
      {"bench", {"util", "scene", "contact", "backend", "observe", "run", "results"}},
      {"study", {"util", "scene", "contact", "backend", "observe", "run", "results", "backends"}},
      {"report", {"util", "scene", "contact", "backend", "observe", "run", "results", "study"}},
      {"app", {"util", "scene", "contact", "backend", "observe", "run", "results", "native_backend", "box2d_backend",
               "backends", "bench", "study", "report"}},
  };
  return rows;
}

/// The layer of a file: its folder under src/, or the backend folder at the top level.
std::string layer_of(const fs::path& relative) {
  auto it = relative.begin();
  if (*it == "src") ++it;
  return it == relative.end() ? std::string() : it->string();
}

struct Violation {
  std::string file, include;
};

std::vector<Violation> violations(const fs::path& root, std::vector<std::string>* unknown_layers) {
  std::vector<Violation> out;
  const std::regex include_line(R"(^\s*#\s*include\s*"([a-z0-9_]+)/)");
  for (const char* top : {"src", "native_backend", "box2d_backend"}) {
    if (!fs::exists(root / top)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".cpp" && ext != ".h")) continue;
      const fs::path rel = fs::relative(e.path(), root);
      const std::string layer = layer_of(rel);
      auto row = allowed_includes().find(layer);
      if (row == allowed_includes().end()) {
        unknown_layers->push_back(rel.string());
        continue;
      }
      std::ifstream in(e.path());
      std::smatch m;
      for (std::string line; std::getline(in, line);)
        if (std::regex_search(line, m, include_line)) {
          const std::string target = m[1];
          if (target != layer && !row->second.count(target)) out.push_back({rel.string(), line});
        }
    }
  }
  return out;
}

TEST(Layering, NoLayerIncludesALayerAboveIt) {
  std::vector<std::string> unknown;
  for (const auto& v : violations(SHAKER_SOURCE_DIR, &unknown)) ADD_FAILURE() << v.file << ": " << v.include;
  for (const auto& f : unknown) ADD_FAILURE() << f << ": in no layer of the table (add its folder to allowed_includes)";
}

TEST(Layering, TheTableHasNoCycle) {
  // Depth-first search over "may include": a cycle would make the order meaningless.
  std::map<std::string, int> state;  // 0 unseen, 1 on the stack, 2 done
  std::function<bool(const std::string&)> cyclic = [&](const std::string& l) {
    if (state[l] == 1) return true;
    if (state[l] == 2) return false;
    state[l] = 1;
    auto row = allowed_includes().find(l);
    if (row != allowed_includes().end())
      for (const auto& t : row->second)
        if (!(l == "scene" && t == "contact") && !(l == "contact" && t == "scene") && cyclic(t)) return true;
    state[l] = 2;
    return false;
  };
  for (const auto& [l, _] : allowed_includes()) EXPECT_FALSE(cyclic(l)) << "cycle through " << l;
}

TEST(Layering, AnUpwardIncludeIsReported) {
  // A tree with one run-layer header that includes the report, and one that includes util only.
  const fs::path root = fs::temp_directory_path() / ("shaker_layering_" + std::to_string(::getpid()));
  fs::create_directories(root / "src/run");
  std::ofstream(root / "src/run/bad.h") << "#pragma once\n#include <vector>\n#include \"report/report.h\"\n";
  std::ofstream(root / "src/run/good.h") << "#pragma once\n#include \"util/spec_error.h\"\n#include \"run/run.h\"\n";
  std::vector<std::string> unknown;
  const auto found = violations(root, &unknown);
  fs::remove_all(root);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].file, "src/run/bad.h");
  EXPECT_TRUE(unknown.empty());
}

}  // namespace
