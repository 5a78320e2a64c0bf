// The cores this process may run on, and pinning the calling thread to some
// of them: the VM's vCPUs need not run at the same speed, so a one-thread
// figure is only comparable when it says which core it ran on
// (docs/performance.md).
#pragma once

#include <pthread.h>
#include <sched.h>

#include <vector>

namespace grainlog::bench {

inline std::vector<int> allowedCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cores;
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return cores;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cores.push_back(c);
  return cores;
}

// Pins the calling thread to `cores` (one core, or all of them again). A
// thread started afterwards inherits the pinning.
inline void pinTo(const std::vector<int>& cores) {
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int c : cores) CPU_SET(c, &set);
  pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
}

}  // namespace grainlog::bench
