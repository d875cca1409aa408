#include "app/shear_sweep.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "app/progress.hpp"
#include "app/shear_store.hpp"
#include "core/error.hpp"

namespace cdrheo::app {

namespace {
// The Debian HDF5 build is not thread-safe: one file operation at a time.
std::mutex h5_mutex;
}  // namespace

bool run_or_load_point(const ShearPoint& pt, const std::string& cache_dir, bool quiet, ShearPointResult& out) {
  const std::string path = point_file(cache_dir, pt);
  {
    std::lock_guard<std::mutex> lock(h5_mutex);
    if (auto hit = load_cached(path, pt)) {
      out = std::move(*hit);
      return true;
    }
  }
  char label[64];
  std::snprintf(label, sizeof label, "nu=%.3f mu=%.2f", pt.nu, pt.shear.mu);
  // A killed sweep resumes each point from its checkpoint beside the cache file.
  RunControl ctl;
  ctl.checkpoint = path + ".ckpt";
  {
    std::lock_guard<std::mutex> lock(h5_mutex);
    std::filesystem::create_directories(cache_dir);
  }
  out = run_shear_point(pt, label, quiet, ctl);
  std::lock_guard<std::mutex> lock(h5_mutex);
  std::filesystem::create_directories(cache_dir);
  save_point(path, out);
  return false;
}

SweepOutcome run_sweep(const std::vector<ShearPoint>& points, const SweepOptions& opt) {
  SweepOutcome o;
  o.results.resize(points.size());
  o.failed.resize(points.size());
  std::vector<char> was_cached(points.size(), 0);
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr failure;
  std::mutex report;
  const unsigned workers = std::max(1u, std::min<unsigned>(opt.threads, static_cast<unsigned>(points.size())));
  auto work = [&] {
    for (std::size_t k; (k = next++) < points.size();) {
      try {
        // Per-point progress lines would interleave between threads.
        was_cached[k] = run_or_load_point(points[k], opt.cache_dir, opt.quiet || workers > 1, o.results[k]);
        std::lock_guard<std::mutex> lock(report);
        ++done;
        if (!opt.quiet)
          std::fprintf(stderr, "[%s] point %zu/%zu (nu=%.3f mu=%.2f) %s%s\n", opt.label.c_str(), done.load(),
                       points.size(), points[k].nu, points[k].shear.mu,
                       was_cached[k] ? "from cache" : ("computed in " + std::to_string(static_cast<int>(o.results[k].wall_seconds)) + " s").c_str(),
                       eta_suffix(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                                  done.load(), points.size()).c_str());
      } catch (const Error& e) {  // this point cannot run (e.g. the packing jams): the others go on
        std::lock_guard<std::mutex> lock(report);
        o.failed[k] = e.what();
        if (!opt.quiet) std::fprintf(stderr, "[%s] point nu=%.3f mu=%.2f failed: %s\n", opt.label.c_str(), points[k].nu, points[k].shear.mu, e.what());
      } catch (...) {
        std::lock_guard<std::mutex> lock(report);
        if (!failure) failure = std::current_exception();
        next = points.size();  // stop handing out work
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  for (std::size_t k = 0; k < points.size(); ++k)
    if (o.failed[k].empty()) (was_cached[k] ? o.cached : o.computed)++;
  return o;
}

}  // namespace cdrheo::app
