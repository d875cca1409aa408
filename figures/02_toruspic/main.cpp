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

#include "store/incline_record.hpp"
#include "cli/cli.hpp"
#include "figkit/figure_output.hpp"
#include "figkit/incline_figure.hpp"
#include "base/error.hpp"
#include "io/table.hpp"
#include "measure/profiles.hpp"

using namespace cdrheo;

namespace {

void draw(const app::SteadyIncline& run) {
  const app::InclinePoint& pt = run.point;
  const app::InclineResult& r = run.result;
  app::FigureOutput& out = run.out;
  const Grains& g = r.snapshot;
  if (g.size() == 0) throw Error("the run kept no snapshot");
  const double Lx = r.pile.Lx, D = pt.material.mean_diameter();
  const double th = pt.incline.theta_deg * std::numbers::pi / 180.0, c = std::cos(th), s = std::sin(th);

  // Lab frame: rotate the incline frame by -theta (gravity (sin, -cos) -> (0, -1)).
  struct Disk {
    std::vector<double> X, Y, x, y, r, vx, fixed, source;
  } d;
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
  double vmax = 0, top = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    add(g.x[k], g.y[k], k);
    if (g.x[k] - g.r[k] < 0) add(g.x[k] + Lx, g.y[k], k);
    if (g.x[k] + g.r[k] > Lx) add(g.x[k] - Lx, g.y[k], k);
    if (g.inv_m[k] != 0.0) {
      vmax = std::max(vmax, g.vx[k]);
      top = std::max(top, g.y[k] + g.r[k]);
    }
  }
  // Strip outline in the lab frame: the periodic edges x = 0 and x = Lx
  // from the base line (y = -r_max) to above the top.
  const double yb = -pt.material.r_max(), yt = top + D;
  const std::vector<double> ex = {0, 0, Lx, Lx}, ey = {yb, yt, yb, yt};
  std::vector<double> EX, EY, edge = {0, 0, 1, 1};
  for (int k = 0; k < 4; ++k) {
    EX.push_back(ex[k] * c + ey[k] * s);
    EY.push_back(-ex[k] * s + ey[k] * c);
  }

  // Snapshot observables for the golden file: bulk packing fraction of the
  // snapshot and its mean velocity along the slope (area-weighted: Q / h).
  measure::SlabGrid grid;
  grid.y0 = 0;
  grid.h = pt.slab_D * D;
  grid.n = static_cast<int>(std::ceil(top / grid.h)) + 1;
  measure::ProfileSums ps(grid, Lx);
  ContactSet none;
  measure::accumulate_profiles(ps, g, none, pt.incline.dt, false);
  const measure::Profiles P = measure::compute_profiles(ps);
  double nu_sum = 0, nu_sq = 0;
  int nb = 0;
  for (int k : r.bulk_slabs)
    if (k < grid.n) {
      nu_sum += P.nu[k];
      nu_sq += P.nu[k] * P.nu[k];
      ++nb;
    }
  if (nb < 2) throw Error("the snapshot has no bulk slabs");
  const double nu_snap = nu_sum / nb;
  const double nu_sd = std::sqrt(std::max(0.0, nu_sq / nb - nu_snap * nu_snap) * nb / (nb - 1));
  double area = 0, flux = 0;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (g.inv_m[k] != 0.0) {
      area += g.r[k] * g.r[k];
      flux += g.r[k] * g.r[k] * g.vx[k];
    }
  const double u_mean = flux / area;
  // Fluctuation of the layer's mean velocity over the averaging window (rows of the series).
  std::vector<double> qa;
  for (std::size_t k = 0; k < r.series.t.size(); ++k)
    if (r.series.averaging[k] > 0) qa.push_back(r.series.flow_rate[k]);
  double qm = 0, qs = 0;
  for (double q : qa) qm += q / static_cast<double>(qa.size());
  for (double q : qa) qs += (q - qm) * (q - qm) / static_cast<double>(qa.size() - 1);
  const double q_rel_sd = std::sqrt(qs) / qm;

  const auto hdr = out.header_lines();
  io::write_table(out.file("grains.dat"), {"X", "Y", "r", "vx", "fixed", "x", "y", "source"},
                  {d.X, d.Y, d.r, d.vx, d.fixed, d.x, d.y, d.source}, hdr);
  auto four = [](double v) { return std::vector<double>(4, v); };
  io::write_table(out.file("strip.dat"),
                  {"X", "Y", "edge", "theta", "mu", "H", "N", "Lx", "vmax", "t", "nu_bulk", "y_surface_over_D"},
                  {EX, EY, edge, four(pt.incline.theta_deg), four(pt.incline.mu), four(pt.pile.H_D),
                   four(static_cast<double>(r.pile.n_mobile)), four(Lx), four(vmax), four(r.snapshot_time),
                   four(r.bulk.at("nu").mean), four(r.y_surface / D)},
                  hdr);

  io::H5Writer h5(out.file("fig02_toruspic.h5"));
  io::write_provenance(h5, out.provenance());
  app::write_incline_point(h5, "/point", r);
  h5.attr("/snapshot", "t", r.snapshot_time);
  h5.attr("/snapshot", "Lx", Lx);
  h5.attr("/snapshot", "theta_deg", pt.incline.theta_deg);
  h5.attr("/snapshot", "nu_bulk", nu_snap);
  h5.attr("/snapshot", "u_mean", u_mean);
  h5.dataset("/snapshot/x", g.x, "length, incline frame, [0, Lx)");
  h5.dataset("/snapshot/y", g.y, "length, incline frame, base centres at 0");
  h5.dataset("/snapshot/vx", g.vx, "length/time");
  h5.dataset("/snapshot/vy", g.vy, "length/time");
  h5.dataset("/snapshot/r", g.r, "length");
  std::vector<double> fixed;
  for (std::size_t k = 0; k < g.size(); ++k) fixed.push_back(g.inv_m[k] == 0.0 ? 1.0 : 0.0);
  h5.dataset("/snapshot/fixed", fixed, "1 for the base grains");
  h5.commit();

  app::golden_pile(out, r);
  // The snapshot ends a chaotic run (a 1e-15 change of the settling step
  // gives another pile): statistical tolerances only.
  char why[300];
  std::snprintf(why, sizeof why,
                "one snapshot: tol = 4 x SD of the %d bulk slab values / sqrt(%d) (SD %.3g), slabs taken as "
                "independent",
                nb, nb, nu_sd);
  out.golden("snapshot_nu_bulk", nu_snap, 0.0, 4 * nu_sd / std::sqrt(static_cast<double>(nb)), why);
  // The flow rate at the end of the run scatters by 6.8% (relative SD)
  // between the seeds 1-6 of the quick preset (measured), more than within
  // one run's averaging window: the larger of the two sets the tolerance.
  constexpr double seed_rel_sd = 0.068;
  std::snprintf(why, sizeof why,
                "one snapshot: tol = 4 x max(relative SD %.3g of the flow rate over the %zu rows of the averaging "
                "window, %.3g between seeds)",
                q_rel_sd, qa.size(), seed_rel_sd);
  out.golden("snapshot_u_mean", u_mean, 4 * std::max(q_rel_sd, seed_rel_sd), 0.0, why);
  if (!run.common.quiet)
    std::fprintf(stderr, "%s\nsnapshot at t = %.4g: bulk nu %.4f (slab SD %.3g), mean u_x %.4g (Q rel SD %.3g)\n",
                 app::summarize(r).c_str(), r.snapshot_time, nu_snap, nu_sd, u_mean, q_rel_sd);
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig02_toruspic", argc, argv, [](app::Cli& cli) {
    return app::run_steady_incline_figure(cli, "fig02_toruspic", CDRHEO_FIGURE_DIR, draw);
  });
}
