#include "study/density_sweeps.hpp"

#include <cmath>

#include "study/cache_option.hpp"
#include "study/presets.hpp"
#include "base/error.hpp"

namespace cdrheo::app {

void add_sweep_options(Cli& cli, SweepSettings& s) {
  cli.add_count("--N", s.base.n, std::size_t{2}, "grains per point");
  cli.add_positive("--strain", s.base.strain, "total shear strain per point", "strain");
  cli.add_nonneg("--avg-from", s.base.avg_from, "start of the steady-state window", "strain");
  cli.add_positive("--dstrain", s.base.shear.dstrain, "time step as a strain increment dt*gamma_dot", "strain");
  cli.add_positive("--tol", s.base.shear.tol, "NLGS relative tolerance", "dimensionless");
  cli.add_count("--max-sweeps", s.base.shear.max_sweeps, 1, "NLGS sweep cap per step");
  cli.add_range("--relax", s.base.shear.relax, 0.0, 2.0, "NLGS over-relaxation factor", "dimensionless", true, true);
  add_cache_option(cli, s.cache_dir);
  on_study(cli, [&s](const Study& st) { apply_sweep_preset(st, s); });
}

std::vector<ShearPoint> density_sweep(const SweepSettings& s, bool frictional) {
  std::vector<ShearPoint> pts;
  for (double nu : frictional ? s.nu_frictional : s.nu_frictionless) {
    ShearPoint p = s.base;
    p.nu = nu;
    p.shear.mu = frictional ? s.mu_frictional : 0.0;
    if (p.avg_from >= p.strain) throw Error("--avg-from must be below --strain");
    pts.push_back(p);
  }
  return pts;
}

DensitySweeps run_density_sweeps(const SweepSettings& s, bool frictional, const SweepOptions& opt) {
  std::vector<ShearPoint> pts = density_sweep(s, false);
  const std::size_t n0 = pts.size();
  if (frictional) {
    const auto f = density_sweep(s, true);
    pts.insert(pts.end(), f.begin(), f.end());
  }
  SweepOutcome all = run_sweep(pts, opt);
  DensitySweeps d;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    SweepOutcome& o = k < n0 ? d.mu0 : d.muf;
    o.results.push_back(std::move(all.results[k]));
    o.failed.push_back(all.failed[k]);
  }
  d.computed = all.computed;
  d.cached = all.cached;
  return d;
}

ShearPoint sweep_point_at(const SweepSettings& s, bool frictional, double nu) {
  const auto pts = density_sweep(s, frictional);
  if (pts.empty()) throw Error("the sweep has no points");
  const ShearPoint* best = &pts.front();
  for (const auto& p : pts)
    if (std::abs(p.nu - nu) < std::abs(best->nu - nu)) best = &p;
  return *best;
}

SweepOptions sweep_run_options(const SweepSettings& s, const CommonOptions& common, const std::string& label) {
  SweepOptions so;
  so.cache_dir = s.cache_dir;
  so.threads = resolve_threads(common.threads);
  so.quiet = common.quiet;
  so.label = label;
  return so;
}

}  // namespace cdrheo::app
