#include "figkit/figure_output.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

#include "base/error.hpp"
#include "io/gnuplot.hpp"

namespace cdrheo::app {

FigureOutput::FigureOutput(Cli& cli, std::string name, std::string inputs, std::string figure_dir)
    : name_(std::move(name)), figure_dir_(std::move(figure_dir)), dir_(cli.output_dir()), no_plot_(cli.common().no_plot) {
  prov_.program = name_;
  prov_.preset = cli.common().preset;
  prov_.seed = cli.common().seed;
  golden_.name = name_;
  golden_.header = io::golden_header("preset=" + prov_.preset + " seed=" + std::to_string(prov_.seed) + " " + inputs,
                                     name_ + " (candidate)");
  if (!no_plot_) io::find_gnuplot();  // fail before the run, not after it
  staging_ = dir_ / (".staging-" + std::to_string(::getpid()));
  std::filesystem::remove_all(staging_);
  std::filesystem::create_directory(staging_);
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

void FigureOutput::golden_steady(const std::string& key, const measure::MeanError& me) {
  constexpr double k = 4.0, inflation = 3.0;
  char why[240];
  std::snprintf(why, sizeof why,
                "steady mean of %zu samples; tol = 4 x (3 x block SE = %.3g): replicas scatter 3x the block SE (measured)",
                me.n, inflation * me.error);
  golden(key, me.mean, 0.0, k * inflation * me.error, why);
}

int FigureOutput::finish(double wall_seconds) {
  io::write_golden(file("golden_candidate.golden"), golden_);
  {
    std::ofstream t(file("timing.txt"));
    t << "program " << name_ << "\npreset " << prov_.preset << "\nwall_seconds " << wall_seconds << "\n";
  }
  for (const auto& e : std::filesystem::directory_iterator(staging_))
    std::filesystem::rename(e.path(), dir_ / e.path().filename());
  std::filesystem::remove(staging_);
  if (!no_plot_) {
    const std::string script = figure_dir_ + "/plot.gp";
    io::run_gnuplot(script, dir_.string(), (dir_ / name_).string());
  }
  return 0;
}

}  // namespace cdrheo::app
