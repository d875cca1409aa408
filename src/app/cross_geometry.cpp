#include "app/cross_geometry.hpp"

#include <chrono>
#include <cstdio>

#include "app/sweep_output.hpp"

namespace cdrheo::app {

void add_cross_geometry_options(Cli& cli, CrossGeometrySettings& s) {
  add_sweep_options(cli, s.shear);
  add_incline_sweep_options(cli, s.incline, false);
}

void finish_cross_geometry_options(const CommonOptions& common, CrossGeometrySettings& s) {
  s.shear.base.seed = common.seed;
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
  std::vector<ShearPoint> sp = density_sweep(s.shear, false);
  const std::size_t n0 = sp.size();
  if (s.frictional) {
    const auto f = density_sweep(s.shear, true);
    sp.insert(sp.end(), f.begin(), f.end());
  }
  SweepOutcome all = run_sweep(sp, so);
  for (std::size_t k = 0; k < sp.size(); ++k) {
    SweepOutcome& o = k < n0 ? r.shear_mu0 : r.shear_muf;
    o.results.push_back(std::move(all.results[k]));
    o.failed.push_back(all.failed[k]);
  }
  std::vector<InclinePoint> ip = angle_sweep(s.incline, false);
  const std::size_t m0 = ip.size();
  if (s.frictional) {
    const auto f = angle_sweep(s.incline, true);
    ip.insert(ip.end(), f.begin(), f.end());
  }
  InclineSweepOutcome inc = run_incline_points(ip, s.incline, "incline");
  for (std::size_t k = 0; k < ip.size(); ++k) (k < m0 ? r.incline_mu0 : r.incline_muf).points.push_back(inc.points[k]);
  if (!s.incline.quiet)
    std::fprintf(stderr, "[cross] shear: %d computed, %d cached; incline: %d computed, %d cached\n", all.computed,
                 all.cached, inc.computed, inc.cached);
  return r;
}

void write_cross_geometry(FigureOutput& out, io::H5Writer& h5, const CrossGeometrySettings& s,
                          const CrossGeometryRuns& r) {
  const auto hdr = out.header_lines();
  write_sweep_h5(h5, "/shear_mu0", r.shear_mu0);
  write_sweep_table(out.file("shear_mu0.dat"), r.shear_mu0, hdr);
  write_incline_sweep_h5(h5, "/incline_mu0", r.incline_mu0);
  write_incline_sweep_table(out.file("incline_mu0.dat"), r.incline_mu0, hdr);
  if (s.frictional) {
    char tag[32];
    std::snprintf(tag, sizeof tag, "mu%g", s.incline.mu_frictional);
    write_sweep_h5(h5, std::string("/shear_") + tag, r.shear_muf);
    write_sweep_table(out.file(std::string("shear_") + tag + ".dat"), r.shear_muf, hdr);
    write_incline_sweep_h5(h5, std::string("/incline_") + tag, r.incline_muf);
    write_incline_sweep_table(out.file(std::string("incline_") + tag + ".dat"), r.incline_muf, hdr);
  }
}

void golden_incline_sweep(FigureOutput& out, const InclineSweepOutcome& o, const std::string& tag,
                          const std::vector<std::string>& quantities) {
  for (const auto& p : o.points) {
    char key[96];
    std::snprintf(key, sizeof key, "incline_%s_theta%g_status", tag.c_str(), p.theta_deg);
    out.golden(key, p.failed.empty() ? static_cast<double>(static_cast<int>(p.status)) : -1.0, 0.0, 0.0,
               "flow status code (0 steady, 1 stopped, 3 accelerating, ...): exact, the preset's angles lie clearly "
               "inside or outside the steady range");
    if (!p.steady()) continue;
    for (const auto& q : quantities) {
      std::snprintf(key, sizeof key, "incline_%s_theta%g_%s", tag.c_str(), p.theta_deg, q.c_str());
      // Figure 8 measured seed-to-seed scatter up to 3x the block SE for the
      // same strip (slow collective fluctuations): golden_steady's inflation.
      out.golden_steady(key, p.bulk.at(q));
    }
  }
}

int run_cross_geometry_figure(Cli& cli, const std::string& name, const std::string& figure_dir,
                              CrossGeometrySettings s, const std::function<void(CrossGeometrySettings&)>& after_parse,
                              const std::function<void(const CrossGeometryFigure&)>& analyse) {
  auto& common = cli.common();
  add_cross_geometry_options(cli, s);
  cli.parse();
  finish_cross_geometry_options(common, s);
  if (after_parse) after_parse(s);
  const auto t0 = std::chrono::steady_clock::now();
  FigureOutput out(cli, name, describe_inputs(s), figure_dir);
  const CrossGeometryRuns r = run_cross_geometry(s);
  io::H5Writer h5(out.file(name + ".h5"));
  io::write_provenance(h5, out.provenance());
  write_cross_geometry(out, h5, s, r);
  analyse({common, s, r, out, h5});
  h5.commit();
  return out.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

}  // namespace cdrheo::app
