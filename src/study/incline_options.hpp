#pragma once
// The incline options every incline driver accepts (figures 2 and 8), with
// the same names, units and validation everywhere; their defaults come from
// the preset (study/presets.hpp).
#include <string>

#include "cli/cli.hpp"
#include "run/incline_point.hpp"

namespace cdrheo::app {

// --theta --mu --H --Lx --dt --settle-dt --tol --max-sweeps --relax --skin
// --t-max --t-min --t-avg --block-time --steady-tol --accel-tol --series-dt
// --sample-every --slab --bulk-margin --fill --ke-rest --ke-flow, bound to pt;
// withdraws the common --threads (an incline run is serial).
void add_incline_options(Cli& cli, InclinePoint& pt);

// After parsing: the seed from the common options; consistency checks
// (check_incline_point), so a bad combination is a one-line error.
void finish_incline_options(const CommonOptions& common, InclinePoint& pt);

// "theta=12 mu=0 H=20 Lx=20 dt=0.004 ..." for golden headers and logs.
std::string describe_inputs(const InclinePoint& pt);

}  // namespace cdrheo::app
