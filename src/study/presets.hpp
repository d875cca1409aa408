#pragma once
// The two compiled studies, `quick` and `paper`: every default a preset sets,
// in one place. A driver's own options override them (cli/cli.hpp: the
// preset is applied first, then the options given).
#include <string>

#include "run/incline_point.hpp"
#include "run/shear_point.hpp"
#include "study/angle_sweeps.hpp"
#include "study/density_sweeps.hpp"

namespace cdrheo::app {

// The time step and NLGS tolerance of a preset, taken from the work-precision
// Pareto front (bench/results/work_precision_*, docs/benchmarks.md):
// quick dt*gd = 1e-3, tol 1e-3; paper dt*gd = 5e-4, tol 1e-3. Shared by the
// single runs and the density sweeps so both use one choice.
void apply_shear_numerics(const std::string& preset, ShearParams& shear);

// Single shear runs (figures 4, 5, 11): quick N = 900, strain 6, window
// [1, 6]; paper N = 2500, strain 10, window [2, 10], as in the paper.
void apply_shear_preset(const std::string& preset, ShearPoint& pt);

// Density sweeps: quick N = 400, strain 4, window [1, 4]; paper N = 2500,
// strain 10, window [2, 10]; the densities of each friction.
void apply_sweep_preset(const std::string& preset, SweepSettings& s);

// The incline point of figures 2 and 8 (theta = 12 deg, mu = 0): quick H =
// 20 <D>, Lx = 20 <D>, dt = 4e-3, t_avg 100, bulk 5 <D> from the base and the
// surface; paper H = 50 <D>, dt = 2e-3, t_avg 400, bulk 10 <D> from both.
void apply_incline_preset(const std::string& preset, InclinePoint& pt);

// Angle sweeps: the incline point's pile, shorter windows for quick, and the
// angles of each friction.
void apply_incline_sweep_preset(const std::string& preset, InclineSweepSettings& s);

}  // namespace cdrheo::app
