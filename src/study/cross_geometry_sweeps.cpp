#include "study/cross_geometry_sweeps.hpp"

#include <cstdio>

namespace cdrheo::app {

void add_cross_geometry_options(Cli& cli, CrossGeometrySettings& s) {
  add_sweep_options(cli, s.shear);
  add_incline_sweep_options(cli, s.incline, false);
  cli.set_help("--mu-frictional", "friction coefficient of the frictional sweeps of both geometries",
               "dimensionless");
}

void finish_cross_geometry_options(const CommonOptions& common, CrossGeometrySettings& s) {
  s.shear.base.seed = common.seed;
  s.shear.mu_frictional = s.incline.mu_frictional;  // one frictional mu for both geometries
  s.incline.cache_dir = s.shear.cache_dir;
  finish_incline_sweep_options(common, s.incline);
}

std::string describe_inputs(const CrossGeometrySettings& s) {
  char buf[600];
  const InclinePoint& b = s.incline.base;
  std::snprintf(buf, sizeof buf,
                "shear: N=%zu strain=%g window=[%g,%g] dstrain=%g tol=%g points=%zu+%zu; incline: H=%g Lx=%g dt=%g "
                "t_avg=%g t_max=%g bulk_margin=%g thetas mu0=%s mu%g=%s",
                s.shear.base.n, s.shear.base.strain, s.shear.base.avg_from, s.shear.base.strain,
                s.shear.base.shear.dstrain, s.shear.base.shear.tol, s.shear.nu_frictionless.size(),
                s.frictional ? s.shear.nu_frictional.size() : 0, b.pile.H_D, b.pile.Lx_D, b.incline.dt, b.t_avg,
                b.t_max, b.bulk_margin_D, s.incline.thetas_mu0_text.c_str(), s.incline.mu_frictional,
                s.frictional ? s.incline.thetas_mu_text.c_str() : "-");
  return buf;
}

CrossGeometryRuns run_cross_geometry(const CrossGeometrySettings& s) {
  CrossGeometryRuns r;
  SweepOptions so;
  so.cache_dir = s.shear.cache_dir;
  so.threads = s.incline.threads;
  so.quiet = s.incline.quiet;
  so.label = "shear";
  // Each geometry's sweeps as one list, so the threads share all its points.
  DensitySweeps all = run_density_sweeps(s.shear, s.frictional, so);
  r.shear_mu0 = std::move(all.mu0);
  r.shear_muf = std::move(all.muf);
  std::vector<InclinePoint> ip = angle_sweep(s.incline, false);
  const std::size_t m0 = ip.size();
  if (s.frictional) {
    const auto f = angle_sweep(s.incline, true);
    ip.insert(ip.end(), f.begin(), f.end());
  }
  InclineSweepOutcome inc = run_incline_points(ip, {s.incline.cache_dir, s.incline.threads, s.incline.quiet, "incline"});
  for (std::size_t k = 0; k < ip.size(); ++k) (k < m0 ? r.incline_mu0 : r.incline_muf).points.push_back(inc.points[k]);
  if (!s.incline.quiet)
    std::fprintf(stderr, "[cross] shear: %d computed, %d cached; incline: %d computed, %d cached\n", all.computed,
                 all.cached, inc.computed, inc.cached);
  return r;
}

}  // namespace cdrheo::app
