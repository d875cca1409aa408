#pragma once
// CPU seconds (user + system) of the whole process, all threads, or of the
// calling thread: the cost measures that stay meaningful when the machine is
// shared (wall time is inflated by other jobs).
#include <sys/resource.h>
#include <time.h>

namespace cdrheo {

inline double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto sec = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return sec(u.ru_utime) + sec(u.ru_stime);
}

// One thread's CPU seconds: the cost of a sweep point that ran on it alone.
inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace cdrheo
