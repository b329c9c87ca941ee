#pragma once
// The cores a benchmark process may run on (its affinity mask), for pinning and for
// stating the machine beside the figures.
#include <sched.h>

#include <vector>

namespace dvp::bench {

inline std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> out;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return out;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) out.push_back(c);
  }
  return out;
}

}  // namespace dvp::bench
