#pragma once
// The shape shared by the single-run incline figures (2, 8): the incline
// options, one point run to a steady flow (an error otherwise), the output
// folder, and the golden entries of the deposited pile.
#include <functional>
#include <string>

#include "cli/cli.hpp"
#include "figkit/figure_output.hpp"
#include "run/incline_point.hpp"

namespace cdrheo::app {

struct SteadyIncline {
  const CommonOptions& common;
  const InclinePoint& point;
  const InclineResult& result;
  FigureOutput& out;
};

// Registers the incline options and --cache, parses, runs the point (or
// reads it from the cache: store/incline_record.hpp) and hands the steady
// run to draw(), which writes the figure's files into out; then finishes the
// output (timing, golden candidate, gnuplot). Returns the exit code.
int run_steady_incline_figure(Cli& cli, const std::string& name, const std::string& figure_dir,
                              const std::function<void(const SteadyIncline&)>& draw);

// Golden entries fixed by the seeded generator alone, before any dynamics
// (grain counts, strip width, insertion column): exact.
void golden_pile(FigureOutput& out, const InclineResult& r);

}  // namespace cdrheo::app
