#include "study/angle_sweeps.hpp"

#include <cstdio>

#include "cli/number_list.hpp"
#include "study/cache_option.hpp"
#include "study/presets.hpp"

namespace cdrheo::app {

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
  cli.add_nonneg("--incline-t-min", b.t_min, "no incline steady/stopped verdict before this time after the tilt",
                 "sqrt(length/g)");
  cli.add_positive("--incline-t-avg", b.t_avg, "incline averaging time once steady", "sqrt(length/g)");
  cli.add_positive("--incline-block-time", b.block_time, "incline profile block length for error bars",
                   "sqrt(length/g)");
  cli.add_nonneg("--incline-bulk-margin", b.bulk_margin_D, "incline bulk: this far from the base and the surface",
                 "mean diameters");
  cli.add_positive("--incline-tol", b.incline.tol, "incline NLGS relative tolerance", "dimensionless");
  cli.add_count("--incline-max-sweeps", b.incline.max_sweeps, 1, "incline NLGS sweep cap per step");
  on_study(cli, [&s](const Study& st) { apply_incline_sweep_preset(st, s); });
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

InclineSweepOutcome run_incline_sweep(const InclineSweepSettings& s, bool frictional) {
  char label[32];
  std::snprintf(label, sizeof label, "incline mu=%g", frictional ? s.mu_frictional : 0.0);
  return run_incline_points(angle_sweep(s, frictional), {s.cache_dir, s.threads, s.quiet, label});
}

}  // namespace cdrheo::app
