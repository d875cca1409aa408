#pragma once
// The shape shared by the figures drawn from the snapshots of one point of
// the mu = 0 density sweep (1, 12): the sweep options and --nu, the point
// nearest nu run or read back from the cache (store/snapshot_point.hpp),
// the output folder whose inputs are the point's and the figure's own, the
// figure's draw(), then the output finished (timing, golden candidate,
// gnuplot).
#include <functional>
#include <string>

#include "cli/cli.hpp"
#include "figkit/figure_output.hpp"
#include "store/snapshot_point.hpp"

namespace cdrheo::app {

struct SnapshotFigure {
  const CommonOptions& common;
  const ShearPoint& point;
  const SnapshotPoint& source;  // the point with its snapshots
  FigureOutput& out;
};

struct SnapshotFigureSpec {
  std::string name;        // e.g. "fig01_lepic"
  std::string figure_dir;  // CDRHEO_FIGURE_DIR of the driver
  std::string nu_help;     // help text of --nu
  // The figure's own options, registered after --nu.
  std::function<void(Cli&)> add_options = [](Cli&) {};
  // Its own inputs (after parsing), appended to the point's in the
  // provenance: " band=0.15", say.
  std::function<std::string()> inputs = [] { return std::string(); };
};

// Registers the options, parses, loads the point, hands it to draw() and
// finishes the output. Returns the exit code.
int run_snapshot_figure(Cli& cli, const SnapshotFigureSpec& spec,
                        const std::function<void(const SnapshotFigure&)>& draw);

}  // namespace cdrheo::app
