// Behaviour is chosen from the tables, never by comparing a backend's or a contact model's name
// (docs/architecture.md): no source file outside the tables compares a string with one of the
// names the tables hold.

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "backends/backend_table.h"
#include "contact/contact_model.h"
#include "contact/contact_model_table.h"
#include "scene/scene_json.h"

namespace {

namespace fs = std::filesystem;

std::vector<std::string> table_names() {
  std::vector<std::string> names;
  for (const auto& b : shaker::backend_table()) names.push_back(b.name);
  for (const auto& m : shaker::contact_model_names()) names.push_back(m);
  // The sub-models of the registry too ("none" is too common a word to mean the tangential row).
  for (const auto& m : shaker::kSubModels)
    if (m.name != "none") names.emplace_back(m.name);
  return names;
}

/// A comparison with a quoted name on either side: == "native", "box2d" !=, .compare("x").
std::regex compare_with(const std::string& name) {
  return std::regex("(==|!=)\\s*\"" + name + "\"|\"" + name + "\"\\s*(==|!=)|compare\\(\"" + name + "\"\\)");
}

std::vector<std::string> compares_in(const fs::path& root, const std::set<std::string>& exempt) {
  std::vector<std::string> hits;
  std::vector<std::regex> patterns;
  for (const auto& n : table_names()) patterns.push_back(compare_with(n));
  for (const char* top : {"src", "native_backend", "box2d_backend"}) {
    if (!fs::exists(root / top)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".cpp" && ext != ".h")) continue;
      const std::string rel = fs::relative(e.path(), root).generic_string();
      if (exempt.count(rel)) continue;
      std::ifstream in(e.path());
      int n = 0;
      for (std::string line; std::getline(in, line);) {
        ++n;
        for (const auto& p : patterns)
          if (std::regex_search(line, p)) hits.push_back(rel + ":" + std::to_string(n) + ": " + line);
      }
    }
  }
  return hits;
}

/// The tables themselves: the reference configuration and the contact-model registry.
const std::set<std::string> kTables = {"src/scene/reference_configuration.h", "src/contact/contact_model_table.h",
                                       "src/contact/contact_model_table.cpp"};

TEST(NameSwitches, NoBackendOrModelNameIsComparedOutsideItsTable) {
  for (const auto& h : compares_in(SHAKER_SOURCE_DIR, kTables)) ADD_FAILURE() << h;
}

TEST(NameSwitches, AComparisonWithANameIsFound) {
  const fs::path root = fs::temp_directory_path() / "shaker_name_switch_probe";
  fs::create_directories(root / "src/run");
  std::ofstream(root / "src/run/probe.cpp") << "bool f(const std::string& b) { return b == \"box2d\"; }\n"
                                            << "bool g(const std::string& m) { return \"paper_linear\" != m; }\n"
                                            << "const char* h() { return \"box2d\"; }\n";
  const auto hits = compares_in(root, {});
  fs::remove_all(root);
  EXPECT_EQ(hits.size(), 2u);
}

TEST(NameSwitches, EveryBackendHasASceneBlockAndEveryBlockABackend) {
  std::set<std::string> rows, blocks;
  for (const auto& b : shaker::backend_table()) rows.insert(b.name);
  for (const auto& b : shaker::backend_block_names()) blocks.insert(b);
  EXPECT_EQ(rows, blocks);
}

}  // namespace
