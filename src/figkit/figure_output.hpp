#pragma once
// Everything a figure driver writes besides its own data: the output folder,
// provenance, the golden candidate (values with tolerances and their
// justification), timing.txt, and the gnuplot call that makes PNG and PDF.
#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "io/golden.hpp"
#include "io/provenance.hpp"
#include "measure/block_average.hpp"

namespace cdrheo::app {

// "mu0", "mu0.4": how groups, tables and golden keys name a friction
// coefficient, from the value run.
std::string friction_tag(double mu);

class FigureOutput {
 public:
  // Call after cli.parse(): creates the output folder (default out/<name>).
  // figure_dir: the driver's source folder holding plot.gp (CDRHEO_FIGURE_DIR).
  FigureOutput(Cli& cli, std::string name, std::string inputs, std::string figure_dir);

  ~FigureOutput();  // a run that failed leaves the folder as it was

  const std::filesystem::path& dir() const { return dir_; }
  // Files are written into a staging folder and moved into dir() together by
  // finish(), so a run that fails half-way never mixes its files with those
  // of an earlier run. The folder is made at the first call; folders that
  // killed runs left behind are removed by the next run (see the .cpp).
  std::string file(const std::string& leaf) const;
  const io::Provenance& provenance() const { return prov_; }
  std::vector<std::string> header_lines() const { return io::provenance_lines(prov_); }

  // Golden candidate entries.
  void golden(const std::string& key, double value, double rel_tol, double abs_tol, const std::string& why);
  // A value from a short exact trajectory: deterministic, so only round-off
  // (amplified by the chaotic dynamics over the window) may change it.
  void golden_exact(const std::string& key, double value, double rel_tol, const std::string& why);
  // A steady-state mean of `replicas` runs. Two or more: tolerance 6 x the
  // error of their mean (measure/replica_mean.hpp), which `make calibration`
  // measured against independent 3-replica means (bench/results/
  // calibration_quick.txt): 6 such errors are 4.2 SD of the difference of
  // two independent means where the errors are honest, 3.4 SD at the worst
  // point measured (ratio 1.25). One run: 4 x (3 x its within-run error:
  // batch means for shear, blocking for the incline bulk), the within-run
  // errors of one quick run being up to 2.2x too small (the incline's gd/sqrt(T);
  // a shear run's 1.4x at the worst calibration point).
  void golden_steady(const std::string& key, const measure::MeanError& me, std::size_t replicas = 1);

  // A value the plot labels itself with (the nu and mu run, ...): a line
  // "name = value" of plot_values.gp, which plot.gp loads.
  void plot_value(const std::string& name, double value);

  // A part of the figure the study's points cannot make (figure 13's
  // alpha(nu) fit without a mu = 0 sweep): a line of not_drawn.txt, which
  // the report lists.
  void not_drawn(const std::string& what);

  // Writes golden_candidate.golden, timing.txt, not_drawn.txt and
  // plot_values.gp, moves
  // every staged file into dir() and removes the files an earlier run wrote
  // there that this one did not (a friction the study no longer has: the
  // list is kept in dir()/.cdrheo_files), then runs <figure_dir>/plot.gp
  // unless --no-plot. Returns the driver's exit code (0).
  int finish(double wall_seconds);

 private:
  std::string name_, figure_dir_;
  std::filesystem::path dir_, staging_;
  io::Provenance prov_;
  bool no_plot_;
  io::GoldenFile golden_;
  std::vector<std::string> not_drawn_;
  std::vector<std::pair<std::string, double>> plot_values_;
};

}  // namespace cdrheo::app
