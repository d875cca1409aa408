#pragma once
// A sweep: a list of independent shear state points. Each point is computed
// (or read back from its cache file, see shear_store.hpp) on its own, so the
// points run in parallel here (--threads) or as separate jobs on a cluster
// (cache_points --index); the results do not depend on which.
#include <string>
#include <vector>

#include "store/point_cache.hpp"
#include "run/shear_point.hpp"

namespace cdrheo::app {

struct SweepOutcome {
  std::vector<ShearPointResult> results;  // in the order of the points
  std::vector<std::string> failed;        // per point: empty, or why it could not run (e.g. jammed)
  int computed = 0, cached = 0;
};

SweepOutcome run_sweep(const std::vector<ShearPoint>& points, const SweepOptions& opt);

// Indices of points that ran and are trusted (distrust_reason empty).
std::vector<std::size_t> trusted_points(const SweepOutcome& o);

// Runs or reuses one point (what a cluster job does); returns true if it was cached.
bool run_or_load_point(const ShearPoint& pt, const std::string& cache_dir, bool quiet, ShearPointResult& out);

}  // namespace cdrheo::app
