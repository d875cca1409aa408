#pragma once
// The simple-shear options every shear driver accepts, with the same names,
// units and validation everywhere; their defaults come from the preset
// (study/presets.hpp).
#include "cli/cli.hpp"
#include "run/shear_point.hpp"

namespace cdrheo::app {

// Registers --N --nu --mu --gamma-dot --dstrain --tol --max-sweeps --skin
// --strain --avg-from --sample-every bound to `pt`, and applies the shared
// preset defaults (quick: N=900, strain 6, window [1, 6]; paper: N=2500,
// strain 10, window [2, 10], as in the paper).
void add_shear_options(Cli& cli, ShearPoint& pt);

// --checkpoint FILE, --checkpoint-every SECONDS, --stop-after STRAIN.
void add_run_control_options(Cli& cli, RunControl& ctl);

// After parsing: the seed from the common options, consistency checks.
void finish_shear_options(const CommonOptions& common, ShearPoint& pt);

}  // namespace cdrheo::app
