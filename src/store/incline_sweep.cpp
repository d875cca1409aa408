#include "store/incline_sweep.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "base/error.hpp"
#include "run/parallel_points.hpp"
#include "run/solver_trust.hpp"
#include "store/incline_record.hpp"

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

InclineSweepOutcome run_incline_points(const std::vector<InclinePoint>& points, const SweepOptions& s) {
  const std::string& label = s.label;
  InclineSweepOutcome o;
  o.points.resize(points.size());
  std::vector<char> was_cached(points.size(), 0);
  const unsigned workers = std::max(1u, std::min<unsigned>(s.threads, static_cast<unsigned>(points.size())));
  std::size_t done = 0;
  const auto failed = parallel_points(
      points.size(), s.threads,
      [&](std::size_t k) {
        // Per-point progress lines would interleave between threads.
        was_cached[k] = run_or_load_incline_point(points[k], s.cache_dir, s.quiet || workers > 1, o.points[k]);
      },
      [&](std::size_t k, const std::string& failure) {
        if (s.quiet) return;
        const InclinePoint& pt = points[k];
        if (!failure.empty()) {
          std::fprintf(stderr, "[%s] point theta=%g mu=%g failed: %s\n", label.c_str(), pt.incline.theta_deg,
                       pt.incline.mu, failure.c_str());
          return;
        }
        ++done;
        std::fprintf(stderr, "[%s] point %zu/%zu (theta=%g mu=%g H=%g) %s: %s\n", label.c_str(), done, points.size(),
                     pt.incline.theta_deg, pt.incline.mu, pt.pile.H_D, was_cached[k] ? "from cache" : "computed",
                     to_string(o.points[k].status));
      });
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!failed[k].empty()) {
      InclineSweepPoint& p = o.points[k];
      p = InclineSweepPoint{};
      p.theta_deg = points[k].incline.theta_deg;
      p.mu = points[k].incline.mu;
      p.H_D = points[k].pile.H_D;
      p.failed = failed[k];
      p.message = failed[k];
      continue;
    }
    (was_cached[k] ? o.cached : o.computed)++;
  }
  return o;
}

}  // namespace cdrheo::app
