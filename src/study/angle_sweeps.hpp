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
#include "study/friction_points.hpp"

namespace cdrheo::app {

struct InclineSweepSettings {
  InclinePoint base;                      // sizes, time step, windows (theta and mu are set per point)
  std::vector<FrictionPoints> frictions;  // angles in degrees per friction coefficient, the study's order
  std::string cache_dir = kDefaultCacheDir;
  int replicas = 1;                       // runs of every point, seeds seed, seed + 1, ... (store/replicas.hpp)
  unsigned threads = 1;                   // points in parallel
  bool quiet = false;
  // --thetas-mu0 "8,12,16": the angles of mu = 0; --thetas-mu and
  // --mu-frictional: the angles and the coefficient of the study's one
  // frictional entry. Shown with the study's values, applied by
  // finish_incline_sweep_options when given.
  std::string thetas_mu0_text, thetas_mu_text;
  double mu_frictional = 0;        // the one frictional entry's; 0: none or several
  double study_mu_frictional = 0;  // as the study gives it
  struct {
    bool thetas_mu0 = false, thetas_mu = false, mu_frictional = false;
  } given;
};

// --incline-H --incline-Lx --incline-dt --incline-t-max --incline-t-min --incline-t-avg
// --incline-block-time --incline-bulk-margin --incline-tol --incline-max-sweeps
// --thetas-mu0 --thetas-mu --mu-frictional, study-aware (all incline ones
// prefixed --incline-, beside the shear sweep's options), and --cache and
// --replicas unless `standalone` is false (a driver that also runs shear
// sweeps shares theirs).
void add_incline_sweep_options(Cli& cli, InclineSweepSettings& s, bool standalone = true);

// After cli.parse(): seed, threads (resolve_threads) and quiet from the
// common options; the friction options given (a --mu-frictional also
// renames that friction in `densities`, the shear sweep of a
// cross-geometry figure); checks every point (check_incline_point).
void finish_incline_sweep_options(const CommonOptions& common, InclineSweepSettings& s,
                                  std::vector<FrictionPoints>* densities = nullptr);

// The points of friction coefficient mu, in the list's order (none if the
// sweep has no such friction).
std::vector<InclinePoint> angle_sweep(const InclineSweepSettings& s, double mu);

// The angle sweep of one friction, run in parallel with its cache.
InclineSweepOutcome run_incline_sweep(const InclineSweepSettings& s, double mu);

}  // namespace cdrheo::app
