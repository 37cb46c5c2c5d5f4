// The time to answer of a set of runs on N CPUs: the costliest-first queue's makespan against
// schedules worked by hand, and the two ways of running a study (experiment after experiment,
// one queue for all).

#include <gtest/gtest.h>

#include "study/machine_time/time_to_answer.h"

namespace shaker {
namespace {

TEST(CostliestFirstMakespan, MatchesSchedulesWorkedByHand) {
  // 4 | 3 ; 3 goes to the CPU free at 3 (6) ; 2 to the one free at 4 (6) ; 2 -> 8 ; 2 -> 8.
  EXPECT_EQ(costliest_first_makespan({2, 3, 2, 4, 2, 3}, 2), 8);
  EXPECT_EQ(costliest_first_makespan({2, 3, 2, 4, 2, 3}, 1), 16);
  EXPECT_EQ(costliest_first_makespan({2, 3, 2, 4, 2, 3}, 6), 4);  // the longest run bounds it
  EXPECT_EQ(costliest_first_makespan({2, 3, 2, 4, 2, 3}, 64), 4);
  EXPECT_EQ(costliest_first_makespan({}, 2), 0);
  // The order given does not matter: the queue sorts.
  EXPECT_EQ(costliest_first_makespan({1, 1, 5}, 2), 5);
}

TEST(TimeToAnswer, OneQueueFillsTheIdleCpuThatExperimentAfterExperimentLeaves) {
  MachineTimeRow a, b_native, b_box2d;
  a.experiment = "a", a.backend = "box2d", a.run_s = {5};
  b_native.experiment = "b", b_native.backend = "native", b_native.run_s = {1, 1, 1};
  b_box2d.experiment = "b", b_box2d.backend = "box2d", b_box2d.run_s = {1, 1};
  const TimeToAnswer t = time_to_answer({a, b_native, b_box2d}, 2);
  EXPECT_EQ(t.cpus, 2);
  EXPECT_EQ(t.one_cpu_s, 10);
  // a alone takes 5 (one CPU idle); b's five runs of 1 s (both backends: one sweep) take 3 on two CPUs.
  EXPECT_EQ(t.by_experiment_s, 8);
  // In one queue the five short runs go beside the long one.
  EXPECT_EQ(t.one_queue_s, 5);
  EXPECT_EQ(time_to_answer({a, b_native, b_box2d}, 1).one_queue_s, 10);
}

}  // namespace
}  // namespace shaker
