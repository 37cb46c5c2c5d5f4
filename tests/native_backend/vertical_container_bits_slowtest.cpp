// A container whose side walls lean by 0 degrees is the vertical container bit for bit: the Table 1
// baseline run with container.wall_tilt_deg = 0 written out ends in the committed record's
// final_state_hash (results/baseline/native, made before side walls could lean).

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace shaker {
namespace {

TEST(VerticalContainerBits, ZeroLeanRunsTheCommittedBaselineBits) {
  test::TempDir dir;
  const auto spec = test::source_dir() / "experiments/baseline.json";
  auto r = test::run_shaker("run '" + spec.string() + "' --backend native --set container.wall_tilt_deg=0 --threads 1 --quiet --out '" +
                            (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto run = test::read_json(dir / "out" / "result.json");
  const auto committed = test::read_json(test::source_dir() / "results/baseline/native/result.json");
  ASSERT_TRUE(run["spec"]["source"]["container"].contains("wall_tilt_deg"));
  EXPECT_EQ(run["final_state_hash"], committed["final_state_hash"]);
}

}  // namespace
}  // namespace shaker
