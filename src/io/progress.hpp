#pragma once
// Progress report on stderr for long runs. Quiet for short runs (< 3 s) so
// tests and quick presets stay silent; at most one line every 2 s otherwise.
// Not thread-safe: call update() from the thread that drives the run.
#include <chrono>
#include <string>

namespace cdrheo::app {

class Progress {
 public:
  // total: value of update() at completion, in `unit` (strain, steps, ...).
  Progress(std::string label, double total, bool quiet, std::string unit = "strain");
  ~Progress();  // ends a dangling in-place line, e.g. when an exception unwinds
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // "[label] strain 1.23/10 (12%)  0.45 strain/s  ETA 19 s"; cheap when it prints nothing.
  void update(double reached);
  // "[label] done: strain 10 in 22.1 s (0.45 strain/s)"; later calls do nothing.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  void emit(const std::string& line, bool final);

  std::string label_, unit_;
  double total_;
  bool quiet_, tty_;
  Clock::time_point start_, last_print_;
  double reached_ = 0;
  bool updated_ = false, printed_ = false, finished_ = false;
  bool dangling_ = false;     // an in-place line without its newline is on screen
  std::size_t last_len_ = 0;  // to blank out the rest of a longer previous line
};

// "19 s", "22.1 s" (fine), "4.2 min", "1.3 h".
std::string format_duration(double seconds, bool fine = false);

// For work done in items that finish in any order (sweep points):
// "  ETA 1.4 min" from the elapsed wall time and the share done; "" when
// nothing or everything is done.
std::string eta_suffix(double elapsed_seconds, std::size_t done, std::size_t total);

}  // namespace cdrheo::app
