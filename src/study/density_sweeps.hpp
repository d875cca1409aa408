#pragma once
// The density sweeps of the shear figures (6, 7, 13, and the snapshot and
// g(d) figures 1 and 3, which reuse the sweep's cached points). One
// definition here, so every driver that names a point asks the cache for
// exactly the same inputs.
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "store/point_cache.hpp"
#include "run/shear_point.hpp"
#include "store/shear_sweep.hpp"

namespace cdrheo::app {

struct SweepSettings {
  ShearPoint base;                    // N, strain, window, dstrain, tol, ... (nu, mu set per point)
  std::vector<double> nu_frictionless, nu_frictional;
  double mu_frictional = 0.4;
  std::string cache_dir = kDefaultCacheDir;
};

// --N --strain --avg-from --dstrain --tol --max-sweeps --cache, preset-aware.
void add_sweep_options(Cli& cli, SweepSettings& s);

// The points of one friction coefficient (mu = 0 or the frictional one).
std::vector<ShearPoint> density_sweep(const SweepSettings& s, bool frictional);

// The mu = 0 sweep and, if frictional, the frictional one, run as one list
// so the threads share all their points; failed points keep their reasons.
struct DensitySweeps {
  SweepOutcome mu0, muf;  // muf empty unless frictional
  int computed = 0, cached = 0;
};
DensitySweeps run_density_sweeps(const SweepSettings& s, bool frictional, const SweepOptions& opt);

// How a driver runs sweep points: in the cache folder, on the threads of
// --threads, quiet with --quiet, `label` naming the progress lines.
SweepOptions sweep_run_options(const SweepSettings& s, const CommonOptions& common, const std::string& label);

// The sweep point closest to nu (for figures that show one point of it).
ShearPoint sweep_point_at(const SweepSettings& s, bool frictional, double nu);

}  // namespace cdrheo::app
