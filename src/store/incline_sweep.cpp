#include "store/incline_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "base/error.hpp"
#include "run/parallel_points.hpp"
#include "run/solver_trust.hpp"
#include "store/incline_record.hpp"
#include "store/replicas.hpp"

namespace cdrheo::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What the sweep keeps of a run (computed, or read back bit-exactly from
// its cache file: the same bits either way).
InclineSweepPoint summary_of(const InclineResult& r) {
  InclineSweepPoint s;
  const InclinePoint& pt = r.point;
  s.theta_deg = pt.incline.theta_deg;
  s.mu = pt.incline.mu;
  s.H_D = pt.pile.H_D;
  s.status = r.status;
  s.message = r.message;
  if (r.status == FlowStatus::steady)
    for (const auto& q : incline_sweep_quantities()) s.bulk[q] = r.bulk.at(q);
  s.t_steady = r.t_steady;
  s.accel_fraction = r.accel_fraction;
  s.y_surface_D = r.profiles.value.y.empty() ? kNaN : r.y_surface / pt.material.mean_diameter();
  s.capped_fraction = r.capped_fraction;
  s.max_overlap_over_D = r.max_overlap_over_D;
  s.sweeps_mean = r.sweeps_mean;
  s.n_mobile = r.pile.n_mobile;
  return s;
}

}  // namespace

std::string InclineSweepPoint::distrust_reason() const {
  return solver_distrust_reason(capped_fraction, max_overlap_over_D);
}

double InclineSweepPoint::tan_theta() const { return std::tan(theta_deg * std::numbers::pi / 180.0); }

std::vector<std::size_t> InclineSweepOutcome::steady_points() const {
  std::vector<std::size_t> k;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].steady()) k.push_back(i);
  return k;
}

double InclineSweepOutcome::lowest_steady_deg() const {
  double lo = kNaN;
  for (std::size_t k : steady_points())
    if (!(points[k].theta_deg >= lo)) lo = points[k].theta_deg;
  return lo;
}

double InclineSweepOutcome::highest_steady_deg() const {
  double hi = kNaN;
  for (std::size_t k : steady_points())
    if (!(points[k].theta_deg <= hi)) hi = points[k].theta_deg;
  return hi;
}

const std::vector<std::string>& incline_sweep_quantities() {
  static const std::vector<std::string> q = {"nu",     "sigma_over_p",    "gd_over_sqrtT",     "T_over_p",
                                             "sigma_over_syy", "N1", "syy_over_weight", "sigma_over_weight",
                                             "p_over_weight"};
  return q;
}

bool run_or_load_incline_point(const InclinePoint& pt, const std::string& cache_dir, bool quiet,
                               InclineSweepPoint& out) {
  bool cached = false;
  std::string file;
  out = summary_of(run_or_load_incline_result(pt, cache_dir, quiet, &cached, &file));
  out.cache_file = file;
  return cached;
}

InclineSweepPoint combine_incline_replicas(std::vector<InclineSweepPoint> runs,
                                           const std::vector<std::uint64_t>& seeds) {
  if (runs.size() < 2) return std::move(runs.at(0));
  std::vector<measure::ReplicaValues> values, usable;
  std::size_t first_usable = runs.size(), first_other = runs.size();
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const InclineSweepPoint& p = runs[r];
    const std::string why = p.distrust_reason();
    values.push_back({seeds.at(r), p.bulk, std::string(to_string(p.status)) + (why.empty() ? "" : " [not trusted: " + why + "]")});
    if (p.steady()) {
      usable.push_back(values.back());
      if (first_usable == runs.size()) first_usable = r;
    } else if (first_other == runs.size()) {
      first_other = r;
    }
  }
  const bool steady = 2 * usable.size() >= runs.size();
  InclineSweepPoint out = std::move(runs[steady ? first_usable : first_other]);
  if (steady) {
    for (auto& [name, me] : out.bulk) me = measure::combine_replicas(usable, name).value;
    for (const InclineSweepPoint& p : runs)
      if (p.steady()) {
        out.capped_fraction = std::max(out.capped_fraction, p.capped_fraction);
        out.max_overlap_over_D = std::max(out.max_overlap_over_D, p.max_overlap_over_D);
      }
  }
  out.message += "; " + std::to_string(usable.size()) + " of " + std::to_string(runs.size()) +
                 " replicas steady and trusted";
  out.replicas = std::move(values);
  return out;
}

InclineSweepOutcome run_incline_points(const std::vector<InclinePoint>& points, const SweepOptions& s, int replicas) {
  const std::vector<InclinePoint> tasks = replica_tasks(points, replicas);
  const std::size_t R = static_cast<std::size_t>(replicas);
  const std::string& label = s.label;
  std::vector<InclineSweepPoint> runs(tasks.size());
  std::vector<char> was_cached(tasks.size(), 0);
  const unsigned workers = std::max(1u, std::min<unsigned>(s.threads, static_cast<unsigned>(tasks.size())));
  std::size_t done = 0;
  auto name = [&](std::size_t k) {
    const InclinePoint& pt = tasks[k];
    char b[96];
    const int len = std::snprintf(b, sizeof b, "theta=%g mu=%g H=%g", pt.incline.theta_deg, pt.incline.mu, pt.pile.H_D);
    if (R > 1) std::snprintf(b + len, sizeof b - len, " replica %zu/%zu", k % R + 1, R);
    return std::string(b);
  };
  const auto failed = parallel_points(
      tasks.size(), s.threads,
      [&](std::size_t k) {
        // Per-point progress lines would interleave between threads.
        was_cached[k] = run_or_load_incline_point(tasks[k], s.cache_dir, s.quiet || workers > 1, runs[k]);
      },
      [&](std::size_t k, const std::string& failure) {
        if (s.quiet) return;
        if (!failure.empty()) {
          std::fprintf(stderr, "[%s] point %s failed: %s\n", label.c_str(), name(k).c_str(), failure.c_str());
          return;
        }
        ++done;
        std::fprintf(stderr, "[%s] point %zu/%zu (%s) %s: %s\n", label.c_str(), done, tasks.size(), name(k).c_str(),
                     was_cached[k] ? "from cache" : "computed", to_string(runs[k].status));
      });
  InclineSweepOutcome o;
  for (std::size_t k = 0; k < points.size(); ++k) {
    std::vector<InclineSweepPoint> mine;
    std::vector<std::uint64_t> seeds;
    std::string failure;
    for (std::size_t r = 0; r < R && failure.empty(); ++r) {
      const std::size_t t = k * R + r;
      if (!failed[t].empty()) {
        failure = R > 1 ? "replica " + std::to_string(r + 1) + " (seed " + std::to_string(tasks[t].seed) + "): " + failed[t]
                        : failed[t];
        break;
      }
      (was_cached[t] ? o.cached : o.computed)++;
      mine.push_back(std::move(runs[t]));
      seeds.push_back(tasks[t].seed);
    }
    if (failure.empty()) {
      o.points.push_back(combine_incline_replicas(std::move(mine), seeds));
      continue;
    }
    InclineSweepPoint p;
    p.theta_deg = points[k].incline.theta_deg;
    p.mu = points[k].incline.mu;
    p.H_D = points[k].pile.H_D;
    p.failed = failure;
    p.message = failure;
    o.points.push_back(std::move(p));
  }
  return o;
}

}  // namespace cdrheo::app
