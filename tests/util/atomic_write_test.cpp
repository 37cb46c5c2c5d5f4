// An atomic write either replaces the file whole or leaves the directory as it was: a write that
// fails for lack of space throws naming the file and removes its temporary file.

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/resource.h>

#include <gtest/gtest.h>

#include "support/test_support.h"
#include "util/atomic_write.h"

namespace shaker {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicWrite, ReplacesTheFileWhole) {
  test::TempDir dir;
  const fs::path f = dir.path() / "a.json";
  write_file_atomic(f, "old");
  write_file_atomic(f, "new content");
  EXPECT_EQ(read(f), "new content");
  EXPECT_EQ(entries(dir.path()), 1) << "a temporary file was left";
}

TEST(AtomicWrite, AFullDiskLeavesTheOldFileAndNoTemporaryFile) {
  test::TempDir dir;
  const fs::path f = dir.path() / "bed_state.csv";
  write_file_atomic(f, "old");
  // A file-size limit makes writes past 4 KiB fail (EFBIG) as a full disk would (ENOSPC).
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  try {
    write_file_atomic(f, std::string(1 << 20, 'x'));
  } catch (const std::exception& e) {
    error = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  ASSERT_FALSE(error.empty()) << "a 1 MiB write past a 4 KiB limit succeeded";
  EXPECT_NE(error.find(f.string()), std::string::npos) << error;
  EXPECT_EQ(read(f), "old");
  EXPECT_EQ(entries(dir.path()), 1) << "the failed write left its temporary file";
}

}  // namespace
}  // namespace shaker
