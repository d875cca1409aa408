#include "figkit/figure_output.hpp"

#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <set>
#include <unistd.h>

#include "base/error.hpp"
#include "base/format.hpp"
#include "io/gnuplot.hpp"
#include "study/study.hpp"

namespace cdrheo::app {

namespace {

std::string host_name() {
  char h[HOST_NAME_MAX + 1] = {};
  return ::gethostname(h, sizeof h) == 0 && h[0] ? h : "host";
}

// Staging folders are .staging-<host>-<pid>. A run killed before finish()
// leaves its folder behind: this host's are removed once their process is
// gone, another host's (a shared output folder on a cluster) once they are a
// day old, the longest a folder lives is the writing at the end of one run.
void remove_abandoned_staging(const std::filesystem::path& dir, const std::string& host) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string mine = ".staging-" + host + "-";
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".staging-", 0) != 0 || !e.is_directory(ec)) continue;
    bool abandoned = false;
    if (name.rfind(mine, 0) == 0) {
      const std::string pid = name.substr(mine.size());
      const long p = pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos ? -1 : std::stol(pid);
      abandoned = p > 0 && ::kill(static_cast<pid_t>(p), 0) != 0 && errno == ESRCH;
    } else {
      const auto age = fs::file_time_type::clock::now() - fs::last_write_time(e.path(), ec);
      abandoned = !ec && age > std::chrono::hours(24);
    }
    if (abandoned) fs::remove_all(e.path(), ec);
  }
}

// Moves the staged files into dir and removes those of the previous run
// (listed in dir/.cdrheo_files) that this run did not write; files cdrheo
// did not write are never touched.
void replace_outputs(const std::filesystem::path& staging, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const fs::path manifest = dir / ".cdrheo_files";
  std::set<std::string> now;
  fs::create_directories(staging);
  for (const auto& e : fs::directory_iterator(staging)) {
    now.insert(e.path().filename().string());
    fs::rename(e.path(), dir / e.path().filename());
  }
  fs::remove(staging);
  std::ifstream old(manifest);
  for (std::string leaf; std::getline(old, leaf);)
    if (!leaf.empty() && leaf.find('/') == std::string::npos && !now.count(leaf)) fs::remove(dir / leaf);
  old.close();
  std::ofstream m(manifest);
  for (const auto& leaf : now) m << leaf << "\n";
}

}  // namespace

std::string friction_tag(double mu) {
  char tag[32];
  std::snprintf(tag, sizeof tag, "mu%g", mu);
  return tag;
}

FigureOutput::FigureOutput(Cli& cli, std::string name, std::string inputs, std::string figure_dir)
    : name_(std::move(name)), figure_dir_(std::move(figure_dir)), dir_(cli.output_dir()), no_plot_(cli.common().no_plot) {
  const Study& study = study_of(cli.common());
  prov_.program = name_;
  prov_.preset = study.name;
  prov_.seed = cli.common().seed;
  prov_.study_file = study.file;
  prov_.study_text = study.text;
  char hash[24];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(study.hash));
  prov_.study_hash = hash;
  prov_.overrides = cli.overrides();
  golden_.name = name_;
  golden_.header = io::golden_header("preset=" + prov_.preset + " seed=" + std::to_string(prov_.seed) + " " + inputs,
                                     name_ + " (candidate)");
  if (!no_plot_) io::find_gnuplot();  // fail before the run, not after it
  const std::string host = host_name();
  remove_abandoned_staging(dir_, host);
  staging_ = dir_ / (".staging-" + host + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(staging_);
}

std::string FigureOutput::file(const std::string& leaf) const {
  // Made at the first file, usually when the runs are over: a run killed
  // before it has nothing to leave behind.
  std::filesystem::create_directories(staging_);
  return (staging_ / leaf).string();
}

FigureOutput::~FigureOutput() {
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
}

void FigureOutput::golden(const std::string& key, double value, double rel_tol, double abs_tol,
                          const std::string& why) {
  if (!std::isfinite(value)) throw Error("golden value '" + key + "' is not finite: the run went wrong");
  golden_.entries.push_back({key, value, rel_tol, abs_tol, why});
}

void FigureOutput::golden_exact(const std::string& key, double value, double rel_tol, const std::string& why) {
  golden(key, value, rel_tol, 0.0, "exact trajectory; " + why);
}

void FigureOutput::golden_steady(const std::string& key, const measure::MeanError& me, std::size_t replicas) {
  char why[240];
  if (replicas >= 2) {
    std::snprintf(why, sizeof why,
                  "steady mean of %zu replicas; tol = 6 x its error %.3g (replica scatter and within-run errors, "
                  "calibrated: bench/results/calibration_quick.txt)",
                  replicas, me.error);
    golden(key, me.mean, 0.0, 6.0 * me.error, why);
    return;
  }
  constexpr double k = 4.0, inflation = 3.0;
  std::snprintf(why, sizeof why,
                "steady mean of one run, %zu samples; tol = 4 x (3 x its within-run SE = %.3g): one quick run's "
                "within-run SE is up to 2.2x too small (incline gd/sqrtT; shear 1.4x at worst, make calibration)",
                me.n, inflation * me.error);
  golden(key, me.mean, 0.0, k * inflation * me.error, why);
}

void FigureOutput::not_drawn(const std::string& what) { not_drawn_.push_back(what); }

void FigureOutput::plot_value(const std::string& name, double value) { plot_values_.emplace_back(name, value); }

int FigureOutput::finish(double wall_seconds) {
  io::write_golden(file("golden_candidate.golden"), golden_);
  {
    std::ofstream t(file("timing.txt"));
    t << "program " << name_ << "\npreset " << prov_.preset << "\nwall_seconds " << wall_seconds << "\n";
  }
  if (!not_drawn_.empty()) {
    std::ofstream t(file("not_drawn.txt"));
    for (const auto& w : not_drawn_) t << w << "\n";
  }
  if (!plot_values_.empty()) {
    std::ofstream t(file("plot_values.gp"));
    for (const auto& [k, v] : plot_values_) t << k << " = " << fmt("%.17g", v) << "\n";
  }
  replace_outputs(staging_, dir_);
  if (!no_plot_) {
    const std::string script = figure_dir_ + "/plot.gp";
    io::run_gnuplot(script, dir_.string(), (dir_ / name_).string());
  }
  return 0;
}

}  // namespace cdrheo::app
