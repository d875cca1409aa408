#pragma once
// The incline options every incline driver accepts (figures 2 and 8), with
// the same names, units and validation everywhere, and their presets.
#include <string>

#include "app/cli.hpp"
#include "app/incline_point.hpp"

namespace cdrheo::app {

// quick: H = 20 <D>, Lx = 20 <D>, dt = 4e-3, t_avg 100, bulk 5 <D> from the
// base and the surface (well under a minute); paper: H = 50 <D>, Lx = 20 <D>,
// dt = 2e-3, t_avg 400, bulk 10 <D> from both (the paper's height). Both at
// theta = 12 deg, mu = 0, the paper's figure 8.
void apply_incline_preset(const std::string& preset, InclinePoint& pt);

// --theta --mu --H --Lx --dt --settle-dt --tol --max-sweeps --relax --skin
// --t-max --t-min --t-avg --block-time --steady-tol --accel-tol --series-dt
// --sample-every --slab --bulk-margin --fill --ke-rest --ke-flow, bound to pt.
void add_incline_options(Cli& cli, InclinePoint& pt);

// After parsing: the seed from the common options; consistency checks
// (check_incline_point), so a bad combination is a one-line error.
void finish_incline_options(const CommonOptions& common, InclinePoint& pt);

// "theta=12 mu=0 H=20 Lx=20 dt=0.004 ..." for golden headers and logs.
std::string describe_inputs(const InclinePoint& pt);

}  // namespace cdrheo::app
