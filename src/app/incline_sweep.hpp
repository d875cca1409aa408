#pragma once
// An angle sweep of the incline: a list of independent incline points
// (theta, mu, the preset's sizes), each run from deposition to its verdict
// (app::run_incline_point) or read back from its cache file (one HDF5 file
// per point in the cache folder, named by a hash of its inputs and the code
// version, as the shear points are). Points run in parallel on `threads`;
// the outcome does not depend on the thread count.
//
// Every point keeps its FlowStatus. Only steady points carry bulk values;
// stopped, creeping, accelerating, decelerating and drifting points are kept
// (and written) so the data themselves state the range of angles with a
// steady flow for each mu: the lowest steady angle approximates the repose
// angle.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/incline_point.hpp"
#include "app/point_cache.hpp"
#include "io/h5file.hpp"
#include "measure/block_average.hpp"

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

// quick: H = 20 <D> (the figure-8 quick point), shorter windows, a few angles
// each side of the steady range; paper: H = 50 <D>, 2-degree steps across it.
// Enough on its own (without a Cli) to run the preset's sweep.
void apply_incline_sweep_preset(const std::string& preset, InclineSweepSettings& s);

// --incline-H --incline-Lx --incline-dt --incline-t-max --incline-t-avg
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

// What the sweep keeps of one point (and reads back from its cache file).
struct InclineSweepPoint {
  double theta_deg = 0, mu = 0, H_D = 0;
  FlowStatus status = FlowStatus::steady;
  std::string message;   // one line: what happened
  std::string failed;    // non-empty: the point could not run at all (status meaningless)
  // Steady points only: bulk means with block-averaging errors of nu,
  // sigma_over_p, gd_over_sqrtT, T_over_p, sigma_over_syy, N1,
  // syy_over_weight, sigma_over_weight, p_over_weight.
  std::map<std::string, measure::MeanError> bulk;
  double t_steady = 0;            // time since the tilt when the plateau was found
  double accel_fraction = 0;      // share of the driving spent accelerating the layer
  double y_surface_D = 0;         // free surface, <D>
  double capped_fraction = 0, max_overlap_over_D = 0, sweeps_mean = 0;
  std::size_t n_mobile = 0;
  std::string cache_file;

  // A steady flow: bulk means exist.
  bool has_bulk() const { return failed.empty() && status == FlowStatus::steady; }
  // "" when the solves are trusted (app/solver_trust.hpp), else the reason.
  std::string distrust_reason() const;
  // Steady and trusted: the points the figures compare, fit and draw.
  bool steady() const { return has_bulk() && distrust_reason().empty(); }
  double tan_theta() const;
};

struct InclineSweepOutcome {
  std::vector<InclineSweepPoint> points;  // in the order of the angles
  int computed = 0, cached = 0;

  std::vector<std::size_t> steady_points() const;  // indices of steady (and trusted) points
  // Lowest / highest steady angle, NaN when no point is steady.
  double lowest_steady_deg() const;
  double highest_steady_deg() const;
};

// Runs or reuses one point (what a cluster job or cache_points does);
// returns true if it was read from the cache.
bool run_or_load_incline_point(const InclinePoint& pt, const std::string& cache_dir, bool quiet,
                               InclineSweepPoint& out);

// The angle sweep of one friction, run in parallel with its cache.
InclineSweepOutcome run_incline_sweep(const InclineSweepSettings& s, bool frictional);

// Any list of incline points (e.g. two heights), same cache and threads.
InclineSweepOutcome run_incline_points(const std::vector<InclinePoint>& points, const InclineSweepSettings& s,
                                       const std::string& label);

// The bulk quantities written for every steady point, in this order.
const std::vector<std::string>& incline_sweep_quantities();

// Table: theta mu H status(0 steady, 1 stopped, ...) steady tan_theta, then
// <q> <q>_err for every quantity (NaN unless steady), t_steady, accel_fraction,
// capped_fraction, max_overlap_over_D; each point's message in the header.
void write_incline_sweep_table(const std::string& path, const InclineSweepOutcome& o,
                               const std::vector<std::string>& header);

// HDF5 under `group`: datasets theta_deg, mu, H_D, status (code), steady,
// tan_theta, <q>, <q>_err, t_steady, accel_fraction, ...; string attributes
// status_<k> and message_<k> per point; steady_range_lo/hi_deg.
void write_incline_sweep_h5(io::H5Writer& h5, const std::string& group, const InclineSweepOutcome& o);

}  // namespace cdrheo::app
