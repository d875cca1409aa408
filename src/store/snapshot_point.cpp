#include "store/snapshot_point.hpp"

#include <cstdio>

#include "store/shear_sweep.hpp"
#include "base/error.hpp"

namespace cdrheo::app {

SnapshotPoint load_snapshot_point(const ShearPoint& pt, const std::string& cache_dir, const std::string& program,
                                  bool quiet) {
  SweepOptions so;
  so.cache_dir = cache_dir;
  so.threads = 1;
  so.quiet = quiet;
  so.label = program;
  SweepOutcome o = run_sweep({pt}, so);
  if (!o.failed[0].empty()) throw Error("the nu = " + std::to_string(pt.nu) + " point could not run: " + o.failed[0]);
  SnapshotPoint sp{std::move(o.results[0]), ""};
  if (sp.result.snapshots.empty()) throw Error("the sweep point kept no snapshot (snapshots = 0)");
  sp.distrust = distrust_reason(sp.result);
  if (!sp.distrust.empty())
    std::fprintf(stderr, "%s: warning: the point is not trusted: %s\n", program.c_str(), sp.distrust.c_str());
  return sp;
}

}  // namespace cdrheo::app
