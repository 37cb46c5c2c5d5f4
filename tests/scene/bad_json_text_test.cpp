// Bad JSON text fails before anything runs, with exit status 2 and a message naming where: a
// number beyond double range, a key given twice, nesting beyond the depth limit, text that is not
// UTF-8, a huge unknown key (quoted cut short) and a spec path that is a directory.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace shaker {
namespace {

std::filesystem::path baseline_file() { return test::source_dir() / "experiments/baseline.json"; }

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

/// Runs `run` on the text as a spec file; the out directory must stay empty (or absent).
test::CommandResult run_text(const test::TempDir& dir, const std::string& text, const std::string& extra = "") {
  std::ofstream(dir / "spec.json", std::ios::binary) << text;
  auto r = test::run_shaker("run " + quoted(dir / "spec.json") + " --quiet --out " + quoted(dir / "out") + " " + extra);
  EXPECT_TRUE(!std::filesystem::exists(dir / "out") || std::filesystem::is_empty(dir / "out")) << r.output;
  return r;
}

std::string baseline_text() { return test::read_text(baseline_file()); }

TEST(JsonText, NumberBeyondDoubleRangeNamesTheField) {
  test::TempDir dir;
  auto r = run_text(dir, R"({"seed":1e400})");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/seed: number beyond the range of a double"), std::string::npos) << r.output;
}

TEST(JsonText, NumberBeyondDoubleRangeInSetNamesTheAssignment) {
  test::TempDir dir;
  auto r = test::run_shaker("run " + quoted(baseline_file()) + " --set seed=1e400 --quiet --out " + quoted(dir / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--set seed: number beyond the range of a double"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(JsonText, NumberBeyondDoubleRangeInAnArrayNamesTheElement) {
  test::TempDir dir;
  auto r = run_text(dir, R"({"observables": [1, -1e999]})");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/observables/1: number beyond the range of a double"), std::string::npos) << r.output;
}

TEST(JsonText, DuplicateKeyNamesItsPointer) {
  test::TempDir dir;
  std::string text = baseline_text();
  const std::string count = "\"count\": 1000";
  ASSERT_NE(text.find(count), std::string::npos);
  text.replace(text.find(count), count.size(), "\"count\": 1000, \"count\": 5");
  auto r = run_text(dir, text);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/particles/count: key \"count\" given twice"), std::string::npos) << r.output;
}

TEST(JsonText, DuplicateKeyInSetValueIsRefused) {
  auto r = test::run_shaker("validate " + quoted(baseline_file()) + " --set 'container={\"width_over_d\":50,\"width_over_d\":9}'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--set container: /width_over_d: key \"width_over_d\" given twice"), std::string::npos) << r.output;
}

TEST(JsonText, DeeplyNestedArraysStopAtTheDepthLimit) {
  test::TempDir dir;
  auto r = run_text(dir, "{\"sweep\": {\"a.b\": " + std::string(200000, '[') + "}}");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nested deeper than 64 levels"), std::string::npos) << r.output.substr(0, 2000);
  EXPECT_LT(r.output.size(), 2000u);
}

TEST(JsonText, DeeplyNestedObjectsStopAtTheDepthLimit) {
  test::TempDir dir;
  std::string text;
  for (int i = 0; i < 50000; ++i) text += "{\"a\":";
  text += "1" + std::string(50000, '}');
  auto r = run_text(dir, text);
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("nested deeper than 64 levels"), std::string::npos) << r.output.substr(0, 2000);
}

TEST(JsonText, SixtyFourLevelsAreAccepted) {
  test::TempDir dir;
  // 64 nested arrays inside the description: the parse passes, the scene check names the field.
  auto r = run_text(dir, "{\"description\": " + std::string(63, '[') + std::string(63, ']') + "}");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/description: expected a string"), std::string::npos) << r.output;
}

TEST(JsonText, InvalidUtf8InSetIsRefusedBeforeTheRun) {
  test::TempDir dir;
  auto r = test::run_shaker("run " + quoted(baseline_file()) + " --set \"$(printf 'description=caf\\351')\" --quiet --out " +
                            quoted(dir / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--set description: not valid UTF-8"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(JsonText, InvalidUtf8InAFileIsRefusedBeforeTheRun) {
  test::TempDir dir;
  std::string text = baseline_text();
  text.replace(text.find("The paper's baseline"), 3, "caf\xe9");
  auto r = run_text(dir, text);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("UTF-8"), std::string::npos) << r.output;
}

TEST(JsonText, HugeUnknownKeyIsQuotedCutShort) {
  test::TempDir dir;
  std::string key(10'000'000, 'k');
  std::string text = baseline_text();
  text.insert(text.find('{') + 1, "\"" + key + "\": 1,");
  auto r = run_text(dir, text);
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find("/" + std::string(60, 'k') + "...: unknown key"), std::string::npos) << r.output.substr(0, 500);
  EXPECT_LT(r.output.size(), 1000u);
}

TEST(JsonText, SpecPathThatIsADirectorySaysSo) {
  test::TempDir dir;
  auto r = test::run_shaker("validate " + quoted(dir.path()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is a directory"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("malformed JSON"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace shaker
