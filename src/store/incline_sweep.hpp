#pragma once
// Incline points run as a sweep: each point is run from deposition to its
// verdict (run::run_incline_point) or read back from its cache file (one
// HDF5 file per point, named by a hash of its key, as the shear points are).
// Points run in parallel on `threads`; the outcome does not depend on the
// thread count.
//
// Every point keeps its FlowStatus. Only steady points carry bulk values;
// stopped, creeping, accelerating, decelerating and drifting points are kept
// (and written) so the data themselves state the range of angles with a
// steady flow for each mu: the lowest steady angle approximates the repose
// angle.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "measure/block_average.hpp"
#include "measure/replica_mean.hpp"
#include "run/incline_point.hpp"
#include "store/point_cache.hpp"

namespace cdrheo::app {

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
  // R >= 2 replicas (store/replicas.hpp): each one's seed, bulk values (none
  // unless steady) and status word (with " [not trusted: ...]" when so).
  // Empty for a point run once.
  std::vector<measure::ReplicaValues> replicas;

  // A steady flow: bulk means exist.
  bool has_bulk() const { return failed.empty() && status == FlowStatus::steady; }
  // "" when the solves are trusted (run/solver_trust.hpp), else the reason.
  std::string distrust_reason() const;
  // Steady and trusted: the points the figures compare, fit and draw.
  bool steady() const { return has_bulk() && distrust_reason().empty(); }
  double tan_theta() const;
};

struct InclineSweepOutcome {
  std::vector<InclineSweepPoint> points;  // in the order of the angles
  int computed = 0, cached = 0;  // replicas

  std::vector<std::size_t> steady_points() const;  // indices of steady (and trusted) points
  // Lowest / highest steady angle, NaN when no point is steady.
  double lowest_steady_deg() const;
  double highest_steady_deg() const;
};

// The bulk quantities kept for every steady point, in this order.
const std::vector<std::string>& incline_sweep_quantities();

// Runs or reuses one point (what a cluster job or cache_points does);
// returns true if it was read from the cache.
bool run_or_load_incline_point(const InclinePoint& pt, const std::string& cache_dir, bool quiet,
                               InclineSweepPoint& out);

// A point from its replicas (replica 0 first, `seeds` theirs). With at least
// half of them steady and trusted, the point is steady: the summary of the
// first such replica with the bulk values combined over all such replicas
// (measure/replica_mean.hpp); otherwise it is the first other replica (a
// stopped or drifting flow, or untrusted solves). The message says how many
// replicas were steady. One replica is returned as it is.
InclineSweepPoint combine_incline_replicas(std::vector<InclineSweepPoint> runs, const std::vector<std::uint64_t>& seeds);

// Any list of incline points (an angle sweep, two heights), each run as
// `replicas` replicas, in parallel with their cache.
InclineSweepOutcome run_incline_points(const std::vector<InclinePoint>& points, const SweepOptions& opt,
                                       int replicas = 1);

}  // namespace cdrheo::app
