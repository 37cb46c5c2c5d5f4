#pragma once
// How many cores this process may use: a Slurm task's CPUs (SLURM_CPUS_PER_TASK), else the CPUs of
// its affinity mask (taskset, cgroups, a Slurm step's binding), else the machine's. The default of
// --jobs, so that an array task given one CPU runs one point at a time.

namespace shaker {

int usable_cores();

}  // namespace shaker
