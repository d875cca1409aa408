#include "store/shear_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "base/error.hpp"
#include "run/parallel_points.hpp"
#include "store/point_cache.hpp"
#include "io/progress.hpp"
#include "store/replicas.hpp"
#include "store/shear_record.hpp"

namespace cdrheo::app {

namespace {
// "nu=0.800 mu=0.40", or under pressure control "I=0.05 mu=0.40": a point in progress lines.
std::string point_label(const ShearPoint& pt) {
  char b[64];
  if (pressure_controlled(pt.shear))
    std::snprintf(b, sizeof b, "I=%g mu=%.2f", prescribed_inertial_number(pt), pt.shear.mu);
  else
    std::snprintf(b, sizeof b, "nu=%.3f mu=%.2f", pt.nu, pt.shear.mu);
  return b;
}
}  // namespace

bool run_or_load_point(const ShearPoint& pt, const std::string& cache_dir, bool quiet, ShearPointResult& out) {
  const std::string path = point_file(cache_dir, pt);
  return load_or_compute(
      path, point_key(pt),
      [&] { out = load_point(path, pt); },
      [&] {
        const std::string label = point_label(pt);
        // A killed sweep resumes each point from its checkpoint beside the cache file.
        RunControl ctl;
        ctl.checkpoint = path + ".ckpt";
        // A continued point: its predecessor first (cached, or run now under its own lock).
        ShearPointResult before;
        if (pt.start_from) {
          run_or_load_point(*pt.start_from, cache_dir, quiet, before);
          if (before.snapshots.empty()) throw Error("the run " + label + " continues kept no final configuration");
          ctl.start = &before.snapshots.back();
        }
        out = run_shear_point(pt, label, quiet, ctl);
      },
      [&] { save_point(path, out); }, quiet);
}

ShearPointResult combine_shear_replicas(std::vector<ShearPointResult> runs,
                                        std::vector<measure::ReplicaValues>& values) {
  values.clear();
  if (runs.size() < 2) return std::move(runs.at(0));
  std::vector<measure::MeanError> drifts;
  for (const ShearPointResult& r : runs) {
    values.push_back({r.point.seed, r.steady, distrust_reason(r)});
    drifts.push_back(r.nu_drift);
  }
  ShearPointResult out = std::move(runs[0]);
  for (auto& [name, me] : out.steady) me = measure::combine_replicas(values, name).value;
  out.wall_seconds = out.cpu_seconds = out.packing_seconds = 0;
  // The longest run's window, the mean relaxation strain, short if any is.
  double sE = 0;
  for (const ShearPointResult& r : runs) {
    sE += r.relaxation_strain / static_cast<double>(runs.size());
    if (r.window_to > out.window_to) {
      out.window_from = r.window_from;
      out.window_to = r.window_to;
    }
    out.window_short = out.window_short || r.window_short;
    out.capped_fraction = std::max(out.capped_fraction, r.capped_fraction);
    out.max_overlap_over_D = std::max(out.max_overlap_over_D, r.max_overlap_over_D);
    out.feedback_clamped_steps = std::max(out.feedback_clamped_steps, r.feedback_clamped_steps);
    out.wall_seconds += r.wall_seconds;
    out.cpu_seconds += r.cpu_seconds;
    out.packing_seconds += r.packing_seconds;
  }
  out.relaxation_strain = sE;
  // The drift of nu combined like the steady values, so the point's drift
  // and pressure offset (nu_drift_z, pressure_z) are in its combined error:
  // one replica's slow mode, seen as a drift of its own, is scatter the
  // point's error carries; a drift every replica shares is a window that
  // began too early (docs/pressure_shear.md).
  if (pressure_controlled(out.point.shear)) out.nu_drift = measure::combine_replicas(drifts).value;
  return out;
}

SweepOutcome run_sweep(const std::vector<ShearPoint>& points, const SweepOptions& opt, int replicas) {
  const std::vector<ShearPoint> tasks = replica_tasks(points, replicas);
  const std::size_t R = static_cast<std::size_t>(replicas);
  std::vector<ShearPointResult> runs(tasks.size());
  std::vector<char> was_cached(tasks.size(), 0);
  const auto start = std::chrono::steady_clock::now();
  const unsigned workers = std::max(1u, std::min<unsigned>(opt.threads, static_cast<unsigned>(tasks.size())));
  std::size_t done = 0;
  auto name = [&](std::size_t k) {
    std::string b = point_label(tasks[k]);
    if (R > 1) b += " replica " + std::to_string(k % R + 1) + "/" + std::to_string(R);
    return b;
  };
  const std::vector<std::string> failed = parallel_points(
      tasks.size(), opt.threads,
      [&](std::size_t k) {
        // Per-point progress lines would interleave between threads.
        was_cached[k] = run_or_load_point(tasks[k], opt.cache_dir, opt.quiet || workers > 1, runs[k]);
      },
      [&](std::size_t k, const std::string& failure) {
        if (opt.quiet) return;
        if (!failure.empty()) {
          std::fprintf(stderr, "[%s] point %s failed: %s\n", opt.label.c_str(), name(k).c_str(), failure.c_str());
          return;
        }
        ++done;
        std::fprintf(stderr, "[%s] point %zu/%zu (%s) %s%s\n", opt.label.c_str(), done, tasks.size(), name(k).c_str(),
                     was_cached[k] ? "from cache"
                                   : ("computed in " + std::to_string(static_cast<int>(runs[k].wall_seconds)) + " s").c_str(),
                     eta_suffix(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), done,
                                tasks.size()).c_str());
      });
  SweepOutcome o;
  o.results.resize(points.size());
  o.failed.resize(points.size());
  o.replicas.resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    std::vector<ShearPointResult> mine;
    for (std::size_t r = 0; r < R; ++r) {
      const std::size_t t = k * R + r;
      if (!failed[t].empty()) {
        o.failed[k] = R > 1 ? "replica " + std::to_string(r + 1) + " (seed " + std::to_string(tasks[t].seed) +
                                  "): " + failed[t]
                            : failed[t];
        break;
      }
      (was_cached[t] ? o.cached : o.computed)++;
      mine.push_back(std::move(runs[t]));
    }
    if (o.failed[k].empty()) o.results[k] = combine_shear_replicas(std::move(mine), o.replicas[k]);
  }
  return o;
}

std::vector<std::size_t> trusted_points(const SweepOutcome& o) {
  std::vector<std::size_t> t;
  for (std::size_t k = 0; k < o.results.size(); ++k)
    if (o.failed[k].empty() && distrust_reason(o.results[k]).empty()) t.push_back(k);
  return t;
}

}  // namespace cdrheo::app
