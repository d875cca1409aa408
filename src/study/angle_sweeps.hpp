#pragma once
// The incline angle sweeps of figures 9, 10 and 14: a list of independent
// incline points (theta, mu, the preset's pile), run or read back through
// the point cache (store/incline_sweep.hpp). One definition here, so every
// driver that names a point asks the cache for exactly the same inputs.
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "run/incline_point.hpp"
#include "store/incline_sweep.hpp"
#include "store/point_cache.hpp"

namespace cdrheo::app {

struct InclineSweepSettings {
  InclinePoint base;                        // sizes, time step, windows (theta and mu are set per point)
  std::vector<double> theta_frictionless;   // degrees, mu = 0
  std::vector<double> theta_frictional;     // degrees, mu = mu_frictional
  double mu_frictional = 0.4;
  std::string cache_dir = kDefaultCacheDir;
  unsigned threads = 1;                     // points in parallel
  bool quiet = false;
  // Command-line text of the angle lists ("8,12,16"), set by the preset and
  // --thetas-mu0 / --thetas-mu, parsed by finish_incline_sweep_options.
  std::string thetas_mu0_text, thetas_mu_text;
};

// --incline-H --incline-Lx --incline-dt --incline-t-max --incline-t-min --incline-t-avg
// --incline-block-time --incline-bulk-margin --incline-tol --incline-max-sweeps
// --thetas-mu0 --thetas-mu --mu-frictional, preset-aware (all incline ones
// prefixed --incline-, beside the shear sweep's options), and --cache unless
// cache_option is false (a driver that also runs shear sweeps shares theirs).
void add_incline_sweep_options(Cli& cli, InclineSweepSettings& s, bool cache_option = true);

// After cli.parse(): seed, threads (resolve_threads) and quiet from the
// common options; checks every point (check_incline_point).
void finish_incline_sweep_options(const CommonOptions& common, InclineSweepSettings& s);

// The points of one friction (mu = 0 or mu_frictional), in angle order.
std::vector<InclinePoint> angle_sweep(const InclineSweepSettings& s, bool frictional);

// The angle sweep of one friction, run in parallel with its cache.
InclineSweepOutcome run_incline_sweep(const InclineSweepSettings& s, bool frictional);

}  // namespace cdrheo::app
