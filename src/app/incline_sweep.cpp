#include "app/incline_sweep.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "app/incline_options.hpp"
#include "app/incline_store.hpp"
#include "app/number_list.hpp"
#include "app/parallel_points.hpp"
#include "app/solver_trust.hpp"
#include "core/error.hpp"
#include "io/table.hpp"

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

std::string join_angles(const std::vector<double>& v) {
  std::string s;
  for (double x : v) {
    char b[32];
    std::snprintf(b, sizeof b, "%s%g", s.empty() ? "" : ",", x);
    s += b;
  }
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

void apply_incline_sweep_preset(const std::string& preset, InclineSweepSettings& s) {
  apply_incline_preset(preset, s.base);
  s.mu_frictional = 0.4;
  if (preset == "paper") {
    // The paper does not list its angles: 2-degree steps over the steady
    // range with one angle that stops below it (and, for mu = 0, one that
    // accelerates above it). Left out because they add nothing to any
    // figure (CPU s, this machine, 2026-12-16): mu = 0 4 deg (6 deg already
    // stops; 77) and 24 deg (22 deg already accelerates; 1788 to t_max,
    // about 600 estimated with the early verdict), and mu = 0.4 16 deg
    // (steady but untrusted at H = 50: 1.5% of its steps at the sweep cap,
    // so never drawn or fitted; 1802). --thetas-mu0 and --thetas-mu add
    // them back.
    s.theta_frictionless = {6, 8, 10, 12, 14, 16, 18, 20, 22};
    s.theta_frictional = {14, 18, 20, 22, 24, 26, 28, 30};
  } else {
    // One angle that stops and one that accelerates on each side of the
    // steady range (first-pass scan: mu = 0 steady 8-20 deg, mu = 0.4 20-26).
    // Not 10 deg for mu = 0: at the edge of the range, it is steady or
    // drifting depending on the deposited pile (it changed with the
    // deposition's tolerance); 12 deg is steady in both.
    s.base.t_avg = 60.0;
    s.base.t_max = 400.0;
    s.theta_frictionless = {4, 12, 14, 18, 26};
    s.theta_frictional = {14, 21, 24, 32};
  }
  s.thetas_mu0_text = join_angles(s.theta_frictionless);
  s.thetas_mu_text = join_angles(s.theta_frictional);
}

void add_incline_sweep_options(Cli& cli, InclineSweepSettings& s, bool cache_option) {
  InclinePoint& b = s.base;
  if (cache_option) add_cache_option(cli, s.cache_dir);
  cli.add_string("--thetas-mu0", s.thetas_mu0_text, "incline angles of the mu = 0 sweep, degrees, comma-separated");
  cli.add_string("--thetas-mu", s.thetas_mu_text, "incline angles of the frictional sweep, degrees, comma-separated");
  cli.add_positive("--mu-frictional", s.mu_frictional, "friction coefficient of the frictional incline sweep",
                   "dimensionless");
  cli.add_positive("--incline-H", b.pile.H_D, "incline pile height", "mean diameters <D> = 1.4");
  cli.add_positive("--incline-Lx", b.pile.Lx_D, "incline strip width, periodic in x", "mean diameters");
  cli.add_positive("--incline-dt", b.incline.dt, "incline time step", "sqrt(length/g); sqrt(<D>/g) = 1.183");
  cli.add_positive("--incline-t-max", b.t_max, "give up on a steady incline flow this long after the tilt",
                   "sqrt(length/g)");
  cli.add_positive("--incline-t-avg", b.t_avg, "incline averaging time once steady", "sqrt(length/g)");
  cli.add_positive("--incline-block-time", b.block_time, "incline profile block length for error bars",
                   "sqrt(length/g)");
  cli.add_nonneg("--incline-bulk-margin", b.bulk_margin_D, "incline bulk: this far from the base and the surface",
                 "mean diameters");
  cli.add_positive("--incline-tol", b.incline.tol, "incline NLGS relative tolerance", "dimensionless");
  cli.add_count("--incline-max-sweeps", b.incline.max_sweeps, 1, "incline NLGS sweep cap per step");
  cli.on_preset([&s](const std::string& preset) { apply_incline_sweep_preset(preset, s); });
}

void finish_incline_sweep_options(const CommonOptions& common, InclineSweepSettings& s) {
  s.base.seed = common.seed;
  s.threads = resolve_threads(common.threads);
  s.quiet = common.quiet;
  s.theta_frictionless = parse_number_list(s.thetas_mu0_text, "--thetas-mu0", 0, 90, "an angle in (0, 90) degrees");
  s.theta_frictional = parse_number_list(s.thetas_mu_text, "--thetas-mu", 0, 90, "an angle in (0, 90) degrees");
  for (bool f : {false, true})
    for (const auto& p : angle_sweep(s, f)) check_incline_point(p);
}

std::vector<InclinePoint> angle_sweep(const InclineSweepSettings& s, bool frictional) {
  std::vector<InclinePoint> pts;
  for (double theta : frictional ? s.theta_frictional : s.theta_frictionless) {
    InclinePoint p = s.base;
    p.incline.theta_deg = theta;
    p.incline.mu = frictional ? s.mu_frictional : 0.0;
    pts.push_back(p);
  }
  return pts;
}

bool run_or_load_incline_point(const InclinePoint& pt, const std::string& cache_dir, bool quiet,
                               InclineSweepPoint& out) {
  bool cached = false;
  std::string file;
  out = summary_of(run_or_load_incline_result(pt, cache_dir, quiet, &cached, &file));
  out.cache_file = file;
  return cached;
}

InclineSweepOutcome run_incline_points(const std::vector<InclinePoint>& points, const InclineSweepSettings& s,
                                       const std::string& label) {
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

InclineSweepOutcome run_incline_sweep(const InclineSweepSettings& s, bool frictional) {
  char label[32];
  std::snprintf(label, sizeof label, "incline mu=%g", frictional ? s.mu_frictional : 0.0);
  return run_incline_points(angle_sweep(s, frictional), s, label);
}

namespace {

double status_code(const InclineSweepPoint& p) {
  return p.failed.empty() ? static_cast<double>(static_cast<int>(p.status)) : -1.0;
}

// The per-point columns shared by the table and the HDF5 datasets.
std::vector<std::pair<std::string, std::vector<double>>> sweep_columns(const InclineSweepOutcome& o) {
  std::vector<std::pair<std::string, std::vector<double>>> c;
  auto col = [&](const std::string& name, auto f) {
    std::vector<double> v;
    for (const auto& p : o.points) v.push_back(f(p));
    c.emplace_back(name, std::move(v));
  };
  col("theta_deg", [](const InclineSweepPoint& p) { return p.theta_deg; });
  col("mu", [](const InclineSweepPoint& p) { return p.mu; });
  col("H_D", [](const InclineSweepPoint& p) { return p.H_D; });
  col("status", status_code);
  col("steady", [](const InclineSweepPoint& p) { return p.steady() ? 1.0 : 0.0; });
  col("tan_theta", [](const InclineSweepPoint& p) { return p.tan_theta(); });
  // Untrusted steady flows keep their values here (steady = 0, trusted = 0).
  for (const auto& q : incline_sweep_quantities()) {
    col(q, [&](const InclineSweepPoint& p) { return p.has_bulk() ? p.bulk.at(q).mean : kNaN; });
    col(q + "_err", [&](const InclineSweepPoint& p) { return p.has_bulk() ? p.bulk.at(q).error : kNaN; });
  }
  col("t_steady", [](const InclineSweepPoint& p) { return p.t_steady; });
  col("accel_fraction", [](const InclineSweepPoint& p) { return p.accel_fraction; });
  col("y_surface_D", [](const InclineSweepPoint& p) { return p.y_surface_D; });
  col("n_mobile", [](const InclineSweepPoint& p) { return static_cast<double>(p.n_mobile); });
  col("capped_fraction", [](const InclineSweepPoint& p) { return p.capped_fraction; });
  col("max_overlap_over_D", [](const InclineSweepPoint& p) { return p.max_overlap_over_D; });
  col("sweeps_mean", [](const InclineSweepPoint& p) { return p.sweeps_mean; });
  col("trusted", [](const InclineSweepPoint& p) { return p.distrust_reason().empty() ? 1.0 : 0.0; });
  return c;
}

std::string status_name(const InclineSweepPoint& p) { return p.failed.empty() ? to_string(p.status) : "failed"; }

// The point's one-line message, with the reason when its solves are not trusted.
std::string message_with_trust(const InclineSweepPoint& p) {
  const std::string why = p.failed.empty() ? p.distrust_reason() : "";
  return why.empty() ? p.message : p.message + " [not trusted: " + why + "]";
}

}  // namespace

void write_incline_sweep_table(const std::string& path, const InclineSweepOutcome& o,
                               const std::vector<std::string>& header) {
  std::vector<std::string> hdr = header;
  hdr.push_back("status codes: -1 failed, 0 steady, 1 stopped, 2 creeping, 3 accelerating, 4 decelerating, 5 drifting");
  hdr.push_back("steady = 1: status steady and trusted (< 1% of steps at the sweep cap, overlaps < 1e-3 <D>); the "
                "figures compare and fit only these");
  char line[96];
  std::snprintf(line, sizeof line, "steady angles: %g to %g deg", o.lowest_steady_deg(), o.highest_steady_deg());
  hdr.push_back(line);
  for (const auto& p : o.points) {
    std::snprintf(line, sizeof line, "theta=%g mu=%g H=%g %s: ", p.theta_deg, p.mu, p.H_D, status_name(p).c_str());
    hdr.push_back(line + message_with_trust(p));
  }
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  for (auto& [n, v] : sweep_columns(o)) {
    names.push_back(n);
    cols.push_back(std::move(v));
  }
  io::write_table(path, names, cols, hdr);
}

void write_incline_sweep_h5(io::H5Writer& h5, const std::string& group, const InclineSweepOutcome& o) {
  const std::string g = group == "/" ? "" : group;
  for (const auto& [n, v] : sweep_columns(o)) h5.dataset(g + "/" + n, v);
  h5.attr(g.empty() ? "/" : g, "status_codes",
          "-1 failed, 0 steady, 1 stopped, 2 creeping, 3 accelerating, 4 decelerating, 5 drifting");
  h5.attr(g.empty() ? "/" : g, "steady_range_lo_deg", o.lowest_steady_deg());
  h5.attr(g.empty() ? "/" : g, "steady_range_hi_deg", o.highest_steady_deg());
  for (std::size_t k = 0; k < o.points.size(); ++k) {
    h5.attr(g.empty() ? "/" : g, "status_" + std::to_string(k), status_name(o.points[k]));
    h5.attr(g.empty() ? "/" : g, "message_" + std::to_string(k), message_with_trust(o.points[k]));
  }
}

}  // namespace cdrheo::app
