#pragma once
// What figures 9, 10 and 14 share: both geometries' sweeps
// (study/cross_geometry_sweeps.hpp) written to HDF5 and tables, golden
// entries for the incline points, and the figure's whole shape.
#include <functional>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "figkit/figure_output.hpp"
#include "study/cross_geometry_sweeps.hpp"

namespace cdrheo::app {

// Per friction run (tag: friction_tag), the HDF5 groups /shear_<tag> and
// /incline_<tag> and the tables shear_<tag>.dat and incline_<tag>.dat, each
// where that friction has points in that geometry.
void write_cross_geometry(FigureOutput& out, io::H5Writer& h5, const CrossGeometryRuns& r);

// What a cross-geometry figure's own analysis receives.
struct CrossGeometryFigure {
  const CommonOptions& common;
  const CrossGeometrySettings& settings;
  const CrossGeometryRuns& runs;
  FigureOutput& out;
  io::H5Writer& h5;  // provenance and the shared groups written; committed after analyse()
};

// The shape shared by figures 9, 10 and 14: registers the cross-geometry
// options (a figure adds its own on cli before the call), parses, lets
// after_parse adjust or check the settings (it may throw, before any run),
// runs both geometries, writes <name>.h5 with provenance and the shared
// groups, hands everything to analyse() and finishes the output. Returns the
// exit code.
int run_cross_geometry_figure(Cli& cli, const std::string& name, const std::string& figure_dir,
                              CrossGeometrySettings s, const std::function<void(CrossGeometrySettings&)>& after_parse,
                              const std::function<void(const CrossGeometryFigure&)>& analyse);

// Golden: each point's flow status (exact: the angles lie clearly inside or
// outside the steady range) and the given bulk quantities of the steady ones.
void golden_incline_sweep(FigureOutput& out, const InclineSweepOutcome& o, const std::string& tag,
                          const std::vector<std::string>& quantities);

}  // namespace cdrheo::app
