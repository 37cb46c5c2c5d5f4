// --jobs defaults to the cores this process may use: a Slurm task's CPUs first.

#include <cstdlib>

#include <gtest/gtest.h>

#include "util/usable_cores.h"

namespace shaker {
namespace {

TEST(UsableCores, ASlurmTaskGetsItsCpusAndOtherwiseTheAffinityMask) {
  const int free = usable_cores();
  EXPECT_GE(free, 1);
  setenv("SLURM_CPUS_PER_TASK", "1", 1);
  EXPECT_EQ(usable_cores(), 1);
  setenv("SLURM_CPUS_PER_TASK", "1x", 1);  // not a count: ignored
  EXPECT_EQ(usable_cores(), free);
  unsetenv("SLURM_CPUS_PER_TASK");
}

}  // namespace
}  // namespace shaker
