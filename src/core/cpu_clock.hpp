#pragma once
// CPU seconds (user + system) of the whole process, all threads: the cost
// measure that stays meaningful when the machine is shared (wall time is
// inflated by other jobs).
#include <sys/resource.h>

namespace cdrheo {

inline double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto sec = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return sec(u.ru_utime) + sec(u.ru_stime);
}

}  // namespace cdrheo
