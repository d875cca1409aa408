#include "study/cross_geometry_sweeps.hpp"

#include <cstdio>

#include "base/format.hpp"
#include "cli/number_list.hpp"
#include "run/relaxation_window.hpp"

namespace cdrheo::app {

void add_cross_geometry_options(Cli& cli, CrossGeometrySettings& s) {
  add_sweep_options(cli, s.shear);
  add_incline_sweep_options(cli, s.incline, false);
  cli.on_given("--replicas", [&s] { s.replicas_given = true; });
  cli.set_help("--replicas", "independent runs of every shear and incline sweep point (seeds --seed, --seed + 1, "
               "...), combined into its value and error; default: the study's, per geometry", "");
  if (s.frictionless_only) {  // nothing frictional to change
    cli.remove("--mu-frictional");
    cli.remove("--thetas-mu");
    return;
  }
  cli.set_help("--mu-frictional", "friction coefficient of the study's one frictional entry, both geometries",
               "dimensionless");
}

void finish_cross_geometry_options(const CommonOptions& common, CrossGeometrySettings& s) {
  s.shear.base.seed = common.seed;
  s.incline.cache_dir = s.shear.cache_dir;
  if (s.replicas_given) s.incline.replicas = s.shear.replicas;
  finish_incline_sweep_options(common, s.incline, &s.shear.frictions);  // one frictional mu for both geometries
  if (s.frictionless_only)
    for (auto* list : {&s.shear.frictions, &s.incline.frictions})
      std::erase_if(*list, [](const FrictionPoints& f) { return f.mu != 0; });
}

namespace {

std::string angles(const std::vector<FrictionPoints>& list) {
  std::string out;
  for (const auto& f : list) {
    out += fmt(" mu%g=", f.mu) + number_list_text(f.values);
  }
  return out;
}

}  // namespace

std::string describe_inputs(const CrossGeometrySettings& s) {
  char buf[560];
  const InclinePoint& b = s.incline.base;
  std::snprintf(buf, sizeof buf,
                "shear: N=%zu %s dstrain=%g tol=%g points=%s replicas=%d; incline: H=%g Lx=%g "
                "dt=%g anderson=%d/%d t_avg=%g t_max=%g bulk_margin=%g replicas=%d thetas",
                s.shear.base.n, window_text(s.shear.base).c_str(), s.shear.base.shear.dstrain, s.shear.base.shear.tol,
                point_counts_text(s.shear.frictions).c_str(),
                s.shear.replicas, b.pile.H_D, b.pile.Lx_D, b.incline.dt, b.incline.anderson, b.incline.anderson_period, b.t_avg, b.t_max, b.bulk_margin_D,
                s.incline.replicas);
  return buf + angles(s.incline.frictions);
}

const FrictionRuns* CrossGeometryRuns::at(double mu) const {
  for (const auto& f : frictions)
    if (f.mu == mu) return &f;
  return nullptr;
}

FrictionRuns* CrossGeometryRuns::at(double mu) {
  return const_cast<FrictionRuns*>(static_cast<const CrossGeometryRuns&>(*this).at(mu));
}

CrossGeometryRuns run_cross_geometry(const CrossGeometrySettings& s) {
  CrossGeometryRuns r;
  for (const auto& f : s.shear.frictions) r.frictions.push_back({f.mu, {}, {}});
  for (const auto& f : s.incline.frictions)
    if (!r.at(f.mu)) r.frictions.push_back({f.mu, {}, {}});
  SweepOptions so;
  so.cache_dir = s.shear.cache_dir;
  so.threads = s.incline.threads;
  so.quiet = s.incline.quiet;
  so.label = "shear";
  // Each geometry's sweeps as one list, so the threads share all its points.
  DensitySweeps all = run_density_sweeps(s.shear, so);
  for (auto& f : all.sweeps) r.at(f.mu)->shear = std::move(f.outcome);
  std::vector<InclinePoint> ip;
  for (const auto& f : s.incline.frictions) {
    const auto pts = angle_sweep(s.incline, f.mu);
    ip.insert(ip.end(), pts.begin(), pts.end());
  }
  InclineSweepOutcome inc =
      run_incline_points(ip, {s.incline.cache_dir, s.incline.threads, s.incline.quiet, "incline"}, s.incline.replicas);
  for (std::size_t k = 0; k < ip.size(); ++k) r.at(ip[k].incline.mu)->incline.points.push_back(inc.points[k]);
  if (!s.incline.quiet)
    std::fprintf(stderr, "[cross] shear: %d computed, %d cached; incline: %d computed, %d cached\n", all.computed,
                 all.cached, inc.computed, inc.cached);
  return r;
}

}  // namespace cdrheo::app
