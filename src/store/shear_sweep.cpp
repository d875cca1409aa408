#include "store/shear_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "run/parallel_points.hpp"
#include "store/point_cache.hpp"
#include "io/progress.hpp"
#include "store/shear_record.hpp"

namespace cdrheo::app {

bool run_or_load_point(const ShearPoint& pt, const std::string& cache_dir, bool quiet, ShearPointResult& out) {
  const std::string path = point_file(cache_dir, pt);
  return load_or_compute(
      path, point_key(pt), [&] { out = load_point(path); },
      [&] {
        char label[64];
        std::snprintf(label, sizeof label, "nu=%.3f mu=%.2f", pt.nu, pt.shear.mu);
        // A killed sweep resumes each point from its checkpoint beside the cache file.
        RunControl ctl;
        ctl.checkpoint = path + ".ckpt";
        out = run_shear_point(pt, label, quiet, ctl);
      },
      [&] { save_point(path, out); }, quiet);
}

SweepOutcome run_sweep(const std::vector<ShearPoint>& points, const SweepOptions& opt) {
  SweepOutcome o;
  o.results.resize(points.size());
  std::vector<char> was_cached(points.size(), 0);
  const auto start = std::chrono::steady_clock::now();
  const unsigned workers = std::max(1u, std::min<unsigned>(opt.threads, static_cast<unsigned>(points.size())));
  std::size_t done = 0;
  o.failed = parallel_points(
      points.size(), opt.threads,
      [&](std::size_t k) {
        // Per-point progress lines would interleave between threads.
        was_cached[k] = run_or_load_point(points[k], opt.cache_dir, opt.quiet || workers > 1, o.results[k]);
      },
      [&](std::size_t k, const std::string& failure) {
        if (opt.quiet) return;
        if (!failure.empty()) {
          std::fprintf(stderr, "[%s] point nu=%.3f mu=%.2f failed: %s\n", opt.label.c_str(), points[k].nu,
                       points[k].shear.mu, failure.c_str());
          return;
        }
        ++done;
        std::fprintf(stderr, "[%s] point %zu/%zu (nu=%.3f mu=%.2f) %s%s\n", opt.label.c_str(), done, points.size(),
                     points[k].nu, points[k].shear.mu,
                     was_cached[k] ? "from cache"
                                   : ("computed in " + std::to_string(static_cast<int>(o.results[k].wall_seconds)) + " s").c_str(),
                     eta_suffix(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), done,
                                points.size()).c_str());
      });
  for (std::size_t k = 0; k < points.size(); ++k)
    if (o.failed[k].empty()) (was_cached[k] ? o.cached : o.computed)++;
  return o;
}

std::vector<std::size_t> trusted_points(const SweepOutcome& o) {
  std::vector<std::size_t> t;
  for (std::size_t k = 0; k < o.results.size(); ++k)
    if (o.failed[k].empty() && distrust_reason(o.results[k]).empty()) t.push_back(k);
  return t;
}

}  // namespace cdrheo::app
