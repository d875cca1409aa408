#pragma once
// One cached sweep point with its snapshots, for the drivers that draw or
// analyse a single configuration of a density sweep (figures 1 and 12): run
// or read back from the cache, an Error if it cannot run or kept no
// snapshot, a warning on stderr if it is not trusted.
#include <string>

#include "run/shear_point.hpp"

namespace cdrheo::app {

struct SnapshotPoint {
  ShearPointResult result;
  std::string distrust;  // distrust_reason(result): empty if trusted
};

SnapshotPoint load_snapshot_point(const ShearPoint& pt, const std::string& cache_dir, const std::string& program,
                                  bool quiet);

}  // namespace cdrheo::app
