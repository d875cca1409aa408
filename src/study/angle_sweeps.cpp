#include "study/angle_sweeps.hpp"

#include <cstdio>

#include "cli/number_list.hpp"
#include "study/cache_option.hpp"
#include "study/replicas_option.hpp"
#include "study/presets.hpp"
#include "base/error.hpp"

namespace cdrheo::app {

void add_incline_sweep_options(Cli& cli, InclineSweepSettings& s, bool standalone) {
  InclinePoint& b = s.base;
  if (standalone) {
    add_replicas_option(cli, s.replicas);
    add_cache_option(cli, s.cache_dir);
  }
  cli.add_string("--thetas-mu0", s.thetas_mu0_text, "incline angles of the mu = 0 sweep, degrees, comma-separated");
  cli.add_string("--thetas-mu", s.thetas_mu_text,
                 "incline angles of the study's one frictional sweep, degrees, comma-separated");
  cli.add_nonneg("--mu-frictional", s.mu_frictional,
                 "friction coefficient of the study's one frictional incline sweep", "dimensionless");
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
  cli.on_given("--thetas-mu0", [&s] { s.given.thetas_mu0 = true; });
  cli.on_given("--thetas-mu", [&s] { s.given.thetas_mu = true; });
  cli.on_given("--mu-frictional", [&s] { s.given.mu_frictional = true; });
  on_study(cli, [&s, figure = figure_key(cli.program())](const Study& st) {
    apply_incline_sweep_preset(st, s, figure);
  });
}

namespace {

// The list's entry of friction mu given these values (added if absent).
void set_values(std::vector<FrictionPoints>& list, double mu, std::vector<double> values) {
  FrictionPoints* f = find_friction(list, mu);
  if (!f) {
    list.push_back({mu, {}});
    f = &list.back();
  }
  f->values = std::move(values);
}

void rename_friction(std::vector<FrictionPoints>& list, double from, double to) {
  if (FrictionPoints* f = find_friction(list, from)) f->mu = to;
}

std::vector<double> angles_of(const std::string& text, const std::string& option) {
  return parse_number_list(text, option, 0, 90, "an angle in (0, 90) degrees");
}

}  // namespace

void finish_incline_sweep_options(const CommonOptions& common, InclineSweepSettings& s,
                                  std::vector<FrictionPoints>* densities) {
  s.base.seed = common.seed;
  s.threads = resolve_threads(common.threads);
  s.quiet = common.quiet;
  const auto& given = s.given;
  if (given.mu_frictional && !(s.mu_frictional > 0)) throw CLI::ValidationError("--mu-frictional", "must be > 0, got 0");
  if ((given.mu_frictional || given.thetas_mu) && s.study_mu_frictional == 0)
    throw Error(std::string(given.mu_frictional ? "--mu-frictional" : "--thetas-mu") +
                ": the study has no single frictional [[friction]] entry to change; give the frictions in a study file");
  if (given.thetas_mu0) set_values(s.frictions, 0.0, angles_of(s.thetas_mu0_text, "--thetas-mu0"));
  if (given.thetas_mu) set_values(s.frictions, s.study_mu_frictional, angles_of(s.thetas_mu_text, "--thetas-mu"));
  if (given.mu_frictional) {
    rename_friction(s.frictions, s.study_mu_frictional, s.mu_frictional);
    if (densities) rename_friction(*densities, s.study_mu_frictional, s.mu_frictional);
  }
  for (const auto& f : s.frictions)
    for (const auto& p : angle_sweep(s, f.mu)) check_incline_point(p);
}

std::vector<InclinePoint> angle_sweep(const InclineSweepSettings& s, double mu) {
  std::vector<InclinePoint> pts;
  const FrictionPoints* f = find_friction(s.frictions, mu);
  for (double theta : f ? f->values : std::vector<double>{}) {
    InclinePoint p = s.base;
    p.incline.theta_deg = theta;
    p.incline.mu = mu;
    pts.push_back(p);
  }
  return pts;
}

InclineSweepOutcome run_incline_sweep(const InclineSweepSettings& s, double mu) {
  char label[32];
  std::snprintf(label, sizeof label, "incline mu=%g", mu);
  return run_incline_points(angle_sweep(s, mu), {s.cache_dir, s.threads, s.quiet, label}, s.replicas);
}

}  // namespace cdrheo::app
