#pragma once
// Pins the calling thread to one CPU for a scope (sched_setaffinity), and restores its mask after.
// Threads started inside the scope inherit the pin, so a multi-threaded backend created while
// pinned runs all its threads on that one CPU. Used to read the speed of each core of a machine
// whose cores run at different speeds (`shaker bench --cpus`).

#include <vector>

namespace shaker {

/// The CPUs this process may run on, ascending.
std::vector<int> allowed_cpus();

class CpuPin {
 public:
  /// cpu < 0: no pin. Throws SpecError("--cpus") for a CPU outside allowed_cpus().
  explicit CpuPin(int cpu);
  ~CpuPin();
  CpuPin(const CpuPin&) = delete;
  CpuPin& operator=(const CpuPin&) = delete;

 private:
  bool pinned_ = false;
  std::vector<int> previous_;
};

}  // namespace shaker
