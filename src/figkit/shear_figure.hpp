#pragma once
// The shape shared by the single-run shear figures (5, 11): one state point,
// its series as a table, HDF5 with provenance, golden candidate with early
// exact values and steady means, then gnuplot.
#include <functional>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "run/shear_point.hpp"

namespace cdrheo::app {

struct SingleShearFigure {
  std::string name;                       // e.g. "fig05_soverpandeoversqrtTvsshear"
  std::string figure_dir;                 // CDRHEO_FIGURE_DIR of the driver
  std::vector<std::string> steady_keys;   // steady means to put in the golden file
  std::vector<std::string> early_columns; // table columns whose early values are golden
  int sample_every = 10;                  // default steps per row
};

int run_single_shear_figure(Cli& cli, const SingleShearFigure& fig);

}  // namespace cdrheo::app
