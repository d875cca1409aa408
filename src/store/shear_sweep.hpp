#pragma once
// A sweep: a list of independent shear state points, each run as R replicas
// (store/replicas.hpp). Each replica is computed (or read back from its cache
// file, store/shear_record.hpp) on its own, so they run in parallel here
// (--threads) or as separate jobs on a cluster (cache_points --index); the
// results do not depend on which.
#include <string>
#include <vector>

#include "measure/replica_mean.hpp"
#include "store/point_cache.hpp"
#include "run/shear_point.hpp"

namespace cdrheo::app {

struct SweepOutcome {
  // In the order of the points. With R >= 2 replicas a result is that of
  // replica 0 (series, snapshots, closures) with the steady values of the
  // combination (measure/replica_mean.hpp) and the worst replica's solver
  // diagnostics (capped fraction, largest overlap; under pressure control,
  // clamped feedback steps), so its solves are trusted when every
  // replica's are. Under pressure control the drift of nu and the mean
  // pressure's offset are the combination's, in its error; timings add up.
  std::vector<ShearPointResult> results;
  std::vector<std::string> failed;  // per point: empty, or why it (one of its replicas) could not run (e.g. jammed)
  // Per point, R >= 2: each replica's seed, steady values and trust ("" trusted).
  // Empty for points run once.
  std::vector<std::vector<measure::ReplicaValues>> replicas;
  int computed = 0, cached = 0;  // replicas
};

// Runs every point as `replicas` replicas (one list for the threads).
SweepOutcome run_sweep(const std::vector<ShearPoint>& points, const SweepOptions& opt, int replicas = 1);

// A point from its replicas (replica 0 first) as run_sweep combines it; one
// replica is returned as it is. Fills `values` with each replica's record
// when there are two or more.
ShearPointResult combine_shear_replicas(std::vector<ShearPointResult> runs,
                                        std::vector<measure::ReplicaValues>& values);

// Indices of points that ran and are trusted (distrust_reason empty).
std::vector<std::size_t> trusted_points(const SweepOutcome& o);

// Runs or reuses one point (what a cluster job does); returns true if it was cached.
bool run_or_load_point(const ShearPoint& pt, const std::string& cache_dir, bool quiet, ShearPointResult& out);

}  // namespace cdrheo::app
