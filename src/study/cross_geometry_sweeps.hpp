#pragma once
// The sweeps of a figure that compares the two geometries (9, 10, 14): the
// shear density sweep(s) and the incline angle sweep(s), sharing one cache
// and run in parallel over --threads.
#include <string>

#include "cli/cli.hpp"
#include "store/incline_sweep.hpp"
#include "store/shear_sweep.hpp"
#include "study/angle_sweeps.hpp"
#include "study/density_sweeps.hpp"

namespace cdrheo::app {

struct CrossGeometrySettings {
  SweepSettings shear;
  InclineSweepSettings incline;   // shares the shear sweep's --cache, and its --replicas when given
  bool frictionless_only = false;  // run only the mu = 0 sweeps (figure 9)
  bool replicas_given = false;     // --replicas: both geometries' (else each its study's)
};

// Both geometries' sweeps of one friction coefficient (either may be empty:
// the study gives that friction densities, angles or both).
struct FrictionRuns {
  double mu = 0;
  SweepOutcome shear;
  InclineSweepOutcome incline;
};

struct CrossGeometryRuns {
  std::vector<FrictionRuns> frictions;  // the shear sweep's order, then incline-only ones
  const FrictionRuns* at(double mu) const;  // nullptr if not run
  FrictionRuns* at(double mu);
};

// Shear sweep options (--N --strain ... --cache) and the incline sweep's.
void add_cross_geometry_options(Cli& cli, CrossGeometrySettings& s);
// After cli.parse(): the friction options, one cache, frictionless_only.
void finish_cross_geometry_options(const CommonOptions& common, CrossGeometrySettings& s);
// One line of inputs for the golden header.
std::string describe_inputs(const CrossGeometrySettings& s);

CrossGeometryRuns run_cross_geometry(const CrossGeometrySettings& s);

}  // namespace cdrheo::app
