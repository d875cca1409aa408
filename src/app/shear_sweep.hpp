#pragma once
// A sweep: a list of independent shear state points. Each point is computed
// (or read back from its cache file, see shear_store.hpp) on its own, so the
// points run in parallel here (--threads) or as separate jobs on a cluster
// (tools/shear_sweep_point); the results do not depend on which.
#include <string>
#include <vector>

#include "app/point_cache.hpp"
#include "app/shear_point.hpp"

namespace cdrheo::app {

struct SweepOptions {
  std::string cache_dir = kDefaultCacheDir;
  unsigned threads = 1;
  bool quiet = false;
  std::string label = "sweep";
};

struct SweepOutcome {
  std::vector<ShearPointResult> results;  // in the order of the points
  std::vector<std::string> failed;        // per point: empty, or why it could not run (e.g. jammed)
  int computed = 0, cached = 0;
};

SweepOutcome run_sweep(const std::vector<ShearPoint>& points, const SweepOptions& opt);

// Runs or reuses one point (what a cluster job does); returns true if it was cached.
bool run_or_load_point(const ShearPoint& pt, const std::string& cache_dir, bool quiet, ShearPointResult& out);

}  // namespace cdrheo::app
