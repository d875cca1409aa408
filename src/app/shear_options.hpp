#pragma once
// The simple-shear options every shear driver accepts, with the same names,
// units and validation everywhere, and the presets they share.
#include "app/cli.hpp"
#include "app/shear_point.hpp"

namespace cdrheo::app {

// Registers --N --nu --mu --gamma-dot --dstrain --tol --max-sweeps --skin
// --strain --avg-from --sample-every bound to `pt`, and applies the shared
// preset defaults (quick: N=900, strain 6, window [1, 6]; paper: N=2500,
// strain 10, window [2, 10], as in the paper).
void add_shear_options(Cli& cli, ShearPoint& pt);

// Sets the preset defaults on `pt` (what add_shear_options registers).
void apply_shear_preset(const std::string& preset, ShearPoint& pt);

// The time step and NLGS tolerance of a preset, taken from the work-precision
// Pareto front (bench/results/work_precision_*, README "Work-precision"):
// quick dt*gd = 1e-3, tol 1e-3; paper dt*gd = 5e-4, tol 1e-3. Shared by the
// single runs and the density sweeps so both use one choice.
void apply_shear_numerics(const std::string& preset, ShearParams& shear);

// --checkpoint FILE, --checkpoint-every SECONDS, --stop-after STRAIN.
void add_run_control_options(Cli& cli, RunControl& ctl);

// After parsing: the seed from the common options, consistency checks.
void finish_shear_options(const CommonOptions& common, ShearPoint& pt);

}  // namespace cdrheo::app
