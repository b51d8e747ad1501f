// CPU seconds of this process (all its threads): the benchmarks' clock, so that a machine shared
// with other work does not inflate their times.
#pragma once

#include <ctime>

namespace phplan::bench {

inline double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace phplan::bench
