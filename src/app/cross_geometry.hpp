#pragma once
// What figures 9 and 10 share: the shear density sweep(s) and the incline
// angle sweep(s) with their caches (both run in parallel over --threads),
// written to HDF5 and tables, and golden entries for the incline points.
#include <functional>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/figure_output.hpp"
#include "app/incline_sweep.hpp"
#include "app/shear_sweep.hpp"
#include "app/sweeps.hpp"

namespace cdrheo::app {

struct CrossGeometrySettings {
  SweepSettings shear;
  InclineSweepSettings incline;  // shares the shear sweep's --cache
  bool frictional = false;       // also the mu = 0.4 sweeps of both geometries
};

struct CrossGeometryRuns {
  SweepOutcome shear_mu0, shear_muf;
  InclineSweepOutcome incline_mu0, incline_muf;
};

// Shear sweep options (--N --strain ... --cache) and the incline sweep's.
void add_cross_geometry_options(Cli& cli, CrossGeometrySettings& s);
// After cli.parse().
void finish_cross_geometry_options(const CommonOptions& common, CrossGeometrySettings& s);
// One line of inputs for the golden header.
std::string describe_inputs(const CrossGeometrySettings& s);

CrossGeometryRuns run_cross_geometry(const CrossGeometrySettings& s);

// HDF5 groups /shear_mu0, /incline_mu0 (and /shear_mu0.4, /incline_mu0.4)
// and the tables shear_mu0.dat, incline_mu0.dat (...).
void write_cross_geometry(FigureOutput& out, io::H5Writer& h5, const CrossGeometrySettings& s,
                          const CrossGeometryRuns& r);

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
