#include "bench/cpu_pin.h"

#include <sched.h>

#include <algorithm>
#include <string>

#include "util/spec_error.h"

namespace shaker {

namespace {

cpu_set_t mask_of(const std::vector<int>& cpus) {
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int c : cpus) CPU_SET(c, &set);
  return set;
}

}  // namespace

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

CpuPin::CpuPin(int cpu) {
  if (cpu < 0) return;
  previous_ = allowed_cpus();
  if (std::find(previous_.begin(), previous_.end(), cpu) == previous_.end()) {
    std::string list;
    for (int c : previous_) list += (list.empty() ? "" : ",") + std::to_string(c);
    throw SpecError("--cpus", "CPU " + std::to_string(cpu) + " is not one this process may run on (allowed: " + list + ")");
  }
  cpu_set_t set = mask_of({cpu});
  if (sched_setaffinity(0, sizeof set, &set) != 0)
    throw SpecError("--cpus", "cannot pin to CPU " + std::to_string(cpu) + " (sched_setaffinity failed)");
  pinned_ = true;
}

CpuPin::~CpuPin() {
  if (!pinned_) return;
  cpu_set_t set = mask_of(previous_);
  sched_setaffinity(0, sizeof set, &set);
}

}  // namespace shaker
