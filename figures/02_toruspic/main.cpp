// Figure 2 (toruspic): snapshot of the steady incline flow. The paper: fixed
// grains (filled) make a stationary rough incline at angle theta on which the
// flowing grains are accumulated and flow; gravity is vertically down.
// Shown: the configuration at the end of the same run as figure 8 (quick:
// H = 20 <D>, paper: H = 50 <D>; theta = 12 deg, mu = 0), drawn in the lab
// frame (the strip rotated by -theta, so gravity points down the page), disks
// to scale; flowing grains as circles shaded by their velocity along the
// slope, base grains filled; the periodic edges of the strip dashed (disks
// crossing them are drawn on both sides).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "analysis/incline_snapshot.hpp"
#include "base/error.hpp"
#include "cli/cli.hpp"
#include "figkit/figure_output.hpp"
#include "figkit/incline_figure.hpp"
#include "io/table.hpp"
#include "store/incline_record.hpp"

using namespace cdrheo;

namespace {

// The disks in the lab frame (the incline frame rotated by -theta, gravity
// (sin, -cos) -> (0, -1)), with their incline-frame positions, and the
// strip's periodic edges x = 0 and x = Lx from the base line (y = -r_max)
// to above the top.
struct LabFrame {
  std::vector<double> X, Y, x, y, r, vx, fixed, source;
  std::vector<double> EX, EY, edge = {0, 0, 1, 1};
  double vmax = 0;  // fastest flowing grain
};

LabFrame lab_frame(const app::InclinePoint& pt, const app::InclineResult& r, double top) {
  const Grains& g = r.snapshot;
  const double Lx = r.pile.Lx;
  const double th = pt.incline.theta_deg * std::numbers::pi / 180.0, c = std::cos(th), s = std::sin(th);
  LabFrame d;
  auto add = [&](double x, double y, std::size_t k) {
    d.X.push_back(x * c + y * s);
    d.Y.push_back(-x * s + y * c);
    d.x.push_back(x);
    d.y.push_back(y);
    d.r.push_back(g.r[k]);
    d.vx.push_back(g.vx[k]);
    d.fixed.push_back(g.inv_m[k] == 0.0 ? 1.0 : 0.0);
    d.source.push_back(static_cast<double>(k));
  };
  for (std::size_t k = 0; k < g.size(); ++k) {
    add(g.x[k], g.y[k], k);
    if (g.x[k] - g.r[k] < 0) add(g.x[k] + Lx, g.y[k], k);
    if (g.x[k] + g.r[k] > Lx) add(g.x[k] - Lx, g.y[k], k);
    if (g.inv_m[k] != 0.0) d.vmax = std::max(d.vmax, g.vx[k]);
  }
  const double yb = -pt.material.r_max(), yt = top + pt.material.mean_diameter();
  const std::vector<double> ex = {0, 0, Lx, Lx}, ey = {yb, yt, yb, yt};
  for (int k = 0; k < 4; ++k) {
    d.EX.push_back(ex[k] * c + ey[k] * s);
    d.EY.push_back(-ex[k] * s + ey[k] * c);
  }
  return d;
}

void write_tables(const app::SteadyIncline& run, const LabFrame& d) {
  const app::InclinePoint& pt = run.point;
  const app::InclineResult& r = run.result;
  const auto hdr = run.out.header_lines();
  io::write_table(run.out.file("grains.dat"), {"X", "Y", "r", "vx", "fixed", "x", "y", "source"},
                  {d.X, d.Y, d.r, d.vx, d.fixed, d.x, d.y, d.source}, hdr);
  auto four = [](double v) { return std::vector<double>(4, v); };
  io::write_table(run.out.file("strip.dat"),
                  {"X", "Y", "edge", "theta", "mu", "H", "N", "Lx", "vmax", "t", "nu_bulk", "y_surface_over_D"},
                  {d.EX, d.EY, d.edge, four(pt.incline.theta_deg), four(pt.incline.mu), four(pt.pile.H_D),
                   four(static_cast<double>(r.pile.n_mobile)), four(r.pile.Lx), four(d.vmax), four(r.snapshot_time),
                   four(r.bulk.at("nu").mean), four(r.y_surface / pt.material.mean_diameter())},
                  hdr);
}

void write_h5(const app::SteadyIncline& run, const app::InclineSnapshotStats& s) {
  const app::InclineResult& r = run.result;
  const Grains& g = r.snapshot;
  io::H5Writer h5(run.out.file("fig02_toruspic.h5"));
  io::write_provenance(h5, run.out.provenance());
  app::write_incline_point(h5, "/point", r);
  h5.attr("/snapshot", "t", r.snapshot_time);
  h5.attr("/snapshot", "Lx", r.pile.Lx);
  h5.attr("/snapshot", "theta_deg", run.point.incline.theta_deg);
  h5.attr("/snapshot", "nu_bulk", s.nu_bulk);
  h5.attr("/snapshot", "u_mean", s.u_mean);
  h5.dataset("/snapshot/x", g.x, "length, incline frame, [0, Lx)");
  h5.dataset("/snapshot/y", g.y, "length, incline frame, base centres at 0");
  h5.dataset("/snapshot/vx", g.vx, "length/time");
  h5.dataset("/snapshot/vy", g.vy, "length/time");
  h5.dataset("/snapshot/r", g.r, "length");
  std::vector<double> fixed;
  for (std::size_t k = 0; k < g.size(); ++k) fixed.push_back(g.inv_m[k] == 0.0 ? 1.0 : 0.0);
  h5.dataset("/snapshot/fixed", fixed, "1 for the base grains");
  h5.commit();
}

// The snapshot ends a chaotic run (a 1e-15 change of the settling step gives
// another pile): statistical tolerances only. The flow rate at the end of the
// run scatters by 6.8% (relative SD) between the seeds 1-6 of the quick
// preset (measured), more than within one run's averaging window: the larger
// of the two sets the tolerance of the mean velocity.
void golden(app::FigureOutput& out, const app::InclineResult& r, const app::InclineSnapshotStats& s) {
  app::golden_pile(out, r);
  char why[300];
  std::snprintf(why, sizeof why,
                "one snapshot: tol = 4 x SD of the %d bulk slab values / sqrt(%d) (SD %.3g), slabs taken as "
                "independent",
                s.bulk_slabs, s.bulk_slabs, s.nu_sd);
  out.golden("snapshot_nu_bulk", s.nu_bulk, 0.0, 4 * s.nu_sd / std::sqrt(static_cast<double>(s.bulk_slabs)), why);
  constexpr double seed_rel_sd = 0.068;
  std::snprintf(why, sizeof why,
                "one snapshot: tol = 4 x max(relative SD %.3g of the flow rate over the %zu rows of the averaging "
                "window, %.3g between seeds)",
                s.flow_rate_rel_sd, s.window_rows, seed_rel_sd);
  out.golden("snapshot_u_mean", s.u_mean, 4 * std::max(s.flow_rate_rel_sd, seed_rel_sd), 0.0, why);
}

void draw(const app::SteadyIncline& run) {
  const app::InclineResult& r = run.result;
  if (r.snapshot.size() == 0) throw Error("the run kept no snapshot");
  const app::InclineSnapshotStats s = app::incline_snapshot_stats(run.point, r);
  write_tables(run, lab_frame(run.point, r, s.top));
  write_h5(run, s);
  golden(run.out, r, s);
  if (!run.common.quiet)
    std::fprintf(stderr, "%s\nsnapshot at t = %.4g: bulk nu %.4f (slab SD %.3g), mean u_x %.4g (Q rel SD %.3g)\n",
                 app::summarize(r).c_str(), r.snapshot_time, s.nu_bulk, s.nu_sd, s.u_mean, s.flow_rate_rel_sd);
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig02_toruspic", argc, argv, [](app::Cli& cli) {
    return app::run_steady_incline_figure(cli, "fig02_toruspic", CDRHEO_FIGURE_DIR, draw);
  });
}
