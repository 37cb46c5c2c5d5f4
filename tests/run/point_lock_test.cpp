// A sweep point is run by one process at a time: a live claim is respected (the point is skipped),
// a claim of a process that is gone is taken over, and the claim is gone once the point ends.

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "run/point_lock.h"
#include "support/test_support.h"

namespace shaker {
namespace {

std::string host() {
  char h[256] = {};
  gethostname(h, sizeof h - 1);
  return h;
}

TEST(PointLock, ALiveClaimIsRespectedAndADeadOneTakenOver) {
  test::TempDir dir;
  {
    PointLock a(dir.path());
    ASSERT_TRUE(a.held());
    PointLock b(dir.path());  // this process is alive: b must not run the point
    EXPECT_FALSE(b.held());
    EXPECT_EQ(b.holder(), host() + " " + std::to_string(getpid()));
  }
  EXPECT_FALSE(std::filesystem::exists(dir / ".running"));  // released at the end
  // A claim by a process that no longer exists (pid beyond the kernel's pid_max).
  std::ofstream(dir / ".running") << host() << " 2147483000\n";
  PointLock c(dir.path());
  EXPECT_TRUE(c.held());
}

TEST(PointLock, ASweepSkipsAPointAnotherLiveProcessRuns) {
  test::TempDir dir;
  nlohmann::json s = test::read_json(test::source_dir() / "experiments/baseline.json");
  s["particles"] = {{"count", 30}, {"diameter", {{"min", 0.0009}, {"max", 0.0011}}}, {"density", 2500}};
  s["container"] = {{"width_over_d", 6}, {"wall_height_over_d", 40}};
  s["run"] = {{"settle", {{"min_time", 0.01}, {"max_time", 0.02}}}, {"warmup_cycles", 0}, {"measure_cycles", 1}};
  s["observables"] = nlohmann::json::array();
  s["seeds"] = {1, 2};
  test::write_json(dir / "s.json", s);
  auto dry = test::run_shaker("run '" + (dir / "s.json").string() + "' --dry-run");
  const std::string first = dry.output.substr(0, dry.output.find('\t'));
  std::filesystem::create_directories(dir / "out" / first);
  std::ofstream(dir / "out" / first / ".running") << host() << " " << getpid() << "\n";  // this test: alive
  auto r = test::run_shaker("run '" + (dir / "s.json").string() + "' --out '" + (dir / "out").string() + "' --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("skip " + first + " (running in process " + host()), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / first / "result.json"));
  EXPECT_NE(r.output.find("points 2/2 done (1 skipped"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace shaker
