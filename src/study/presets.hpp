#pragma once
// A study (study/study.hpp) applied to the settings each kind of driver
// runs: the single shear runs, the density sweeps, the incline run of
// figures 2 and 8 and the angle sweeps. A driver's own options override
// these (cli/cli.hpp: the study is applied first, then the options given).
#include "run/incline_point.hpp"
#include "run/shear_point.hpp"
#include "study/angle_sweeps.hpp"
#include "study/density_sweeps.hpp"
#include "study/study.hpp"

namespace cdrheo::app {

// dstrain, tol, relax, sweep cap and skin of every simple-shear run.
void apply_shear_numerics(const Study& s, ShearParams& shear);

// Single shear runs (figures 4, 5, 11): [single_shear], [shear], [material].
void apply_shear_preset(const Study& s, ShearPoint& pt);

// Density sweeps: [density_sweep], [shear], [material] and the densities
// of every [[friction]] entry that figure ("fig06", or "": all) draws.
void apply_sweep_preset(const Study& s, SweepSettings& sw, const std::string& figure);

// The incline run of figures 2 and 8: [incline], [material].
void apply_incline_preset(const Study& s, InclinePoint& pt);

// Angle sweeps: [incline] with the windows of [angle_sweep], and the angles
// of every [[friction]] entry that figure draws.
void apply_incline_sweep_preset(const Study& s, InclineSweepSettings& sw, const std::string& figure);

}  // namespace cdrheo::app
