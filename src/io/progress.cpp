#include "io/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace cdrheo::app {
namespace {

constexpr double kSilentSeconds = 3.0;    // runs shorter than this print nothing
constexpr double kIntervalSeconds = 2.0;  // minimum gap between two updates

// 1.23, 10, 0.45, 12345 - never 1.23e+04 for step counts.
std::string fmt_num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, std::fabs(x) >= 100 ? "%.0f" : "%.3g", x);
  return buf;
}

double seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

std::string format_duration(double s, bool fine) {
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, fine ? "%.1f s" : "%.0f s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

std::string eta_suffix(double elapsed, std::size_t done, std::size_t total) {
  if (done == 0 || done >= total) return "";
  return "  ETA " + format_duration(elapsed * static_cast<double>(total - done) / static_cast<double>(done));
}

Progress::Progress(std::string label, double total, bool quiet, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      quiet_(quiet),
      tty_(::isatty(::fileno(stderr)) == 1),
      start_(Clock::now()) {}

Progress::~Progress() {
  if (dangling_) std::fputc('\n', stderr);
}

void Progress::update(double reached) {
  if (quiet_ || finished_) return;
  reached_ = reached;
  updated_ = true;
  const auto now = Clock::now();
  const double t = seconds(now - start_);
  if (t < kSilentSeconds || (printed_ && seconds(now - last_print_) < kIntervalSeconds)) return;
  printed_ = true;
  last_print_ = now;

  const double rate = reached / t;
  const double pct = total_ > 0 ? 100 * reached / total_ : 0;
  const std::string eta = rate > 0 ? format_duration(std::max(0.0, total_ - reached) / rate) : "?";
  char pct_buf[16];
  std::snprintf(pct_buf, sizeof pct_buf, "%.0f%%", pct);
  emit("[" + label_ + "] " + unit_ + " " + fmt_num(reached) + "/" + fmt_num(total_) + " (" + pct_buf +
           ")  " + fmt_num(rate) + " " + unit_ + "/s  ETA " + eta,
       false);
}

void Progress::finish() {
  if (quiet_ || finished_) return;
  finished_ = true;
  const double t = seconds(Clock::now() - start_);
  if (t < kSilentSeconds) return;
  const double value = updated_ ? reached_ : total_;  // report what was reached, not the plan
  emit("[" + label_ + "] done: " + unit_ + " " + fmt_num(value) + " in " + format_duration(t, true) +
           " (" + fmt_num(value / t) + " " + unit_ + "/s)",
       true);
}

void Progress::emit(const std::string& line, bool final) {
  if (tty_) {  // rewrite the same terminal line; pad to erase a longer previous one
    std::string padded = line;
    if (padded.size() < last_len_) padded.append(last_len_ - padded.size(), ' ');
    last_len_ = line.size();
    std::fprintf(stderr, "\r%s%s", padded.c_str(), final ? "\n" : "");
    dangling_ = !final;
  } else {  // logs and pipes: one line per update
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace cdrheo::app
