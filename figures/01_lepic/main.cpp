// Figure 1 (lepic): snapshot of the sheared Lees-Edwards cell in steady
// state. The paper: each grain has a mean velocity gamma_dot y along x; the
// centre of the cell is x = y = 0. Shown: the last snapshot of the mu = 0
// sweep point at nu = 0.80 (the cached point figures 6, 7 and 13 use), disks
// to scale coloured by the fluctuating speed |v~ - <v~>| / sqrt(T), the
// primitive cell, and bands of the images just above (shifted by +offset)
// and below (-offset) as they would appear.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "store/shear_record.hpp"
#include "cli/cli.hpp"
#include "store/snapshot_point.hpp"
#include "figkit/figure_output.hpp"
#include "study/density_sweeps.hpp"
#include "base/error.hpp"
#include "io/table.hpp"
#include "measure/mechanics.hpp"

using namespace cdrheo;

namespace {

// |v~ - <v~>| / sqrt(T) per grain, T the translational granular temperature
// <v~^2> - <v~>^2 (so the ratio has mean square exactly 1).
std::vector<double> speed_ratio(const Grains& g, double& T) {
  const std::size_t n = g.size();
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < n; ++k) {
    mx += g.vx[k];
    my += g.vy[k];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  T = granular_temperature(g, false);
  if (!(T > 0)) throw Error("the snapshot has no velocity fluctuations (T = 0): cannot scale the speeds");
  std::vector<double> s(n);
  for (std::size_t k = 0; k < n; ++k) s[k] = std::hypot(g.vx[k] - mx, g.vy[k] - my) / std::sqrt(T);
  return s;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// Where grain (x, y) appears in the image above (y + L, x + offset) or below
// (y - L, x - offset), x brought into the cell's range. The image geometry is
// LeesEdwardsCell's: the separation from a reference point on the top (bottom)
// edge at x = 0 to a grain in the lower (upper) half goes through exactly that
// image, and its dx is reduced into [-L/2, L/2].
struct Point {
  double x, y;
};
Point image_above(const LeesEdwardsCell& c, double x, double y) {  // needs y < 0
  const Separation s = c.separation(0.0, c.L() / 2, x, y);
  return {s.dx, c.L() / 2 + s.dy};
}
Point image_below(const LeesEdwardsCell& c, double x, double y) {  // needs y > 0
  const Separation s = c.separation(0.0, -c.L() / 2, x, y);
  return {s.dx, -c.L() / 2 + s.dy};
}
// The copy one period away in x (same y) for a disk that crosses the left or
// right edge, so that the picture clipped to the cell's x-range is seamless:
// the separation from the far edge at the same height.
Point x_copy(const LeesEdwardsCell& c, double x, double y) {
  const double ref = x > 0 ? -c.L() / 2 : c.L() / 2;
  const Separation s = c.separation(ref, y, x, y);
  return {ref + s.dx, y};
}

struct Disks {
  std::vector<double> x, y, r, speed, side, source;
  void add(Point p, double r_, double sp, double sd, std::size_t src) {
    x.push_back(p.x);
    y.push_back(p.y);
    r.push_back(r_);
    speed.push_back(sp);
    side.push_back(sd);
    source.push_back(static_cast<double>(src));
  }
};

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig01_lepic", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    app::SweepSettings s;
    app::add_sweep_options(cli, s);
    double nu = 0.80, band = 0.15;
    int snapshot = -1;
    cli.add_range("--nu", nu, 0.0, 0.9, "packing fraction shown (the nearest point of the mu = 0 sweep)",
                  "dimensionless", true, true);
    cli.add_range("--band", band, 0.0, 0.5, "height of the image bands drawn above and below the cell", "L", true);
    cli.add_count("--snapshot", snapshot, -1,
                  "which of the point's snapshots to draw (0 = first of the steady window, -1 = the last)");
    cli.parse();
    s.base.seed = common.seed;
    const auto t0 = std::chrono::steady_clock::now();
    const app::ShearPoint pt = app::sweep_point_at(s, false, nu);

    char inputs[256];
    std::snprintf(inputs, sizeof inputs, "N=%zu nu=%g mu=%g strain=%g window=[%g,%g] dstrain=%g tol=%g band=%g", pt.n,
                  pt.nu, pt.shear.mu, pt.strain, pt.avg_from, pt.strain, pt.shear.dstrain, pt.shear.tol, band);
    app::FigureOutput out(cli, "fig01_lepic", inputs, CDRHEO_FIGURE_DIR);

    const app::SnapshotPoint sp = app::load_snapshot_point(pt, s.cache_dir, "fig01_lepic", common.quiet);
    const app::ShearPointResult& r = sp.result;
    const std::string& distrust = sp.distrust;

    // Speed ratios of every snapshot: the scatter of their means sets the
    // tolerance of the one drawn (the last).
    std::vector<double> snap_means, snap_strain;
    for (const auto& sn : r.snapshots) {
      double T = 0;
      snap_means.push_back(mean(speed_ratio(sn.grains, T)));
      snap_strain.push_back(sn.strain);
    }
    if (snapshot >= static_cast<int>(r.snapshots.size()))
      throw Error("--snapshot " + std::to_string(snapshot) + ": the point kept only " +
                  std::to_string(r.snapshots.size()) + " snapshots");
    const app::Snapshot& sn = snapshot < 0 ? r.snapshots.back() : r.snapshots[static_cast<std::size_t>(snapshot)];
    const LeesEdwardsCell& cell = sn.cell;
    const Grains& g = sn.grains;
    const double L = cell.L(), off = cell.offset();
    double T = 0;
    const std::vector<double> speed = speed_ratio(g, T);
    const double mean_speed = mean(speed);
    double sd_speed = 0;  // spread of |v~|/sqrt(T) over the grains of this snapshot
    for (double v : speed) sd_speed += (v - mean_speed) * (v - mean_speed);
    sd_speed = std::sqrt(sd_speed / static_cast<double>(speed.size() - 1));
    // Sampling error of the self-normalised mean <s> = <|v|> / sqrt(<|v|^2>)
    // for independent grains (delta method, <s^2> = 1): the SD of
    // q = s - <s> s^2 / 2 over sqrt(N). Smaller than sd(s)/sqrt(N) because a
    // snapshot with fast grains also has a large T.
    double sd_q = 0, mq = 0;
    for (double v : speed) mq += (v - mean_speed * v * v / 2) / static_cast<double>(speed.size());
    for (double v : speed) sd_q += (v - mean_speed * v * v / 2 - mq) * (v - mean_speed * v * v / 2 - mq);
    sd_q = std::sqrt(sd_q / static_cast<double>(speed.size() - 1));
    double sd_snap = 0;  // snapshot-to-snapshot spread of the mean
    const double mm = mean(snap_means);
    for (double v : snap_means) sd_snap += (v - mm) * (v - mm);
    sd_snap = snap_means.size() > 1 ? std::sqrt(sd_snap / static_cast<double>(snap_means.size() - 1)) : 0.0;
    const double packing = total_disk_area(g) / cell.area();
    double r_max = 0;
    for (double x : g.r) r_max = std::max(r_max, x);

    // Primitive disks (plus x copies of those crossing the side edges), then
    // the image bands, each filled to band + r_max so clipping leaves no gaps.
    Disks prim, img;
    for (std::size_t k = 0; k < g.size(); ++k) {
      prim.add({g.x[k], g.y[k]}, g.r[k], speed[k], 0, k);
      if (g.x[k] + g.r[k] > L / 2 || g.x[k] - g.r[k] < -L / 2)
        prim.add(x_copy(cell, g.x[k], g.y[k]), g.r[k], speed[k], 0, k);
    }
    const double reach = band * L + r_max;
    for (std::size_t k = 0; k < g.size(); ++k) {
      for (int side : {+1, -1}) {
        const bool in = side > 0 ? (g.y[k] < -L / 2 + reach && g.y[k] < 0) : (g.y[k] >= L / 2 - reach && g.y[k] > 0);
        if (!in) continue;
        const Point p = side > 0 ? image_above(cell, g.x[k], g.y[k]) : image_below(cell, g.x[k], g.y[k]);
        img.add(p, g.r[k], speed[k], side, k);
        if (p.x + g.r[k] > L / 2 || p.x - g.r[k] < -L / 2) img.add(x_copy(cell, p.x, p.y), g.r[k], speed[k], side, k);
      }
    }
    // Where the side edge of the image cells lies in the bands: the image of
    // the primitive cell's left edge x = -L/2.
    const double edge_above = image_above(cell, -L / 2, -L / 4).x;
    const double edge_below = image_below(cell, -L / 2, L / 4).x;

    const auto hdr = out.header_lines();
    io::write_table(out.file("grains.dat"), {"x", "y", "r", "speed_over_sqrtT", "source"},
                    {prim.x, prim.y, prim.r, prim.speed, prim.source}, hdr);
    io::write_table(out.file("images.dat"), {"x", "y", "r", "speed_over_sqrtT", "side", "source"},
                    {img.x, img.y, img.r, img.speed, img.side, img.source}, hdr);
    const std::vector<double> cx = {-L / 2, L / 2, L / 2, -L / 2, -L / 2}, cy = {-L / 2, -L / 2, L / 2, L / 2, -L / 2};
    auto rep = [](double v) { return std::vector<double>(5, v); };
    io::write_table(out.file("cell.dat"),
                    {"x", "y", "L", "offset_folded", "band", "strain", "nu", "mu", "N", "edge_above", "edge_below",
                     "mean_speed", "trusted"},
                    {cx, cy, rep(L), rep(off >= L / 2 ? off - L : off), rep(band * L), rep(sn.strain), rep(pt.nu), rep(pt.shear.mu),
                     rep(static_cast<double>(g.size())), rep(edge_above), rep(edge_below), rep(mean_speed),
                     rep(distrust.empty() ? 1.0 : 0.0)},
                    hdr);

    io::H5Writer h5(out.file("fig01_lepic.h5"));
    io::write_provenance(h5, out.provenance());
    app::write_shear_point(h5, "/point", r);
    h5.attr("/snapshot", "strain", sn.strain);
    h5.attr("/snapshot", "L", L);
    h5.attr("/snapshot", "offset", off);
    h5.attr("/snapshot", "packing_fraction", packing);
    h5.attr("/snapshot", "T", T);
    h5.attr("/snapshot", "mean_speed_over_sqrtT", mean_speed);
    h5.attr("/snapshot", "sd_speed_over_sqrtT", sd_speed);
    h5.attr("/snapshot", "trusted", static_cast<std::int64_t>(distrust.empty()));
    h5.attr("/snapshot", "distrust_reason", distrust);
    h5.dataset("/snapshot/x", g.x, "length");
    h5.dataset("/snapshot/y", g.y, "length");
    h5.dataset("/snapshot/vx", g.vx, "length/time, peculiar");
    h5.dataset("/snapshot/vy", g.vy, "length/time, peculiar");
    h5.dataset("/snapshot/w", g.w, "1/time, about -gamma_dot/2");
    h5.dataset("/snapshot/r", g.r, "length");
    h5.dataset("/snapshot/speed_over_sqrtT", speed, "dimensionless, |v~ - <v~>| / sqrt(T), T translational");
    h5.dataset("/images/x", img.x, "length");
    h5.dataset("/images/y", img.y, "length");
    h5.dataset("/images/r", img.r, "length");
    h5.dataset("/images/side", img.side, "+1 image above (x + offset), -1 image below (x - offset)");
    h5.dataset("/images/source", img.source, "index of the grain in /snapshot");
    h5.attr("/images", "band", band * L);
    h5.dataset("/speed_over_snapshots/strain", snap_strain, "strain");
    h5.dataset("/speed_over_snapshots/mean_speed_over_sqrtT", snap_means, "dimensionless");
    h5.attr("/speed_over_snapshots", "sd_of_means", sd_snap);
    h5.commit();

    // Golden. Packing fraction and offset are exact functions of the stored
    // configuration. The offset advances by dstrain * L per step and is
    // reduced into [0, L); after a whole strain it is 0 up to accumulated
    // round-off, which can land just below L: the golden value is the offset
    // folded into [-L/2, L/2), with an absolute round-off tolerance.
    out.golden_exact("packing_fraction", packing, 1e-12, "sum pi r^2 / L^2 of the stored snapshot");
    const double folded = off >= L / 2 ? off - L : off;
    char why[320];
    std::snprintf(why, sizeof why,
                  "exact: offset at strain %g folded into [-L/2, L/2), L = %.6g; abs tol 1e-9 L covers the round-off of "
                  "%lld offset increments",
                  sn.strain, L, static_cast<long long>(r.steps));
    out.golden("offset_folded", folded, 1e-12, 1e-9 * L, why);
    // The mean speed ratio of one snapshot scatters between snapshots:
    // tolerance 4 x the larger of the measured snapshot-to-snapshot standard
    // deviation and the one-snapshot sampling error of the ratio (grains
    // taken as independent, delta method above).
    const double se_grains = sd_q / std::sqrt(static_cast<double>(g.size()));
    const double spread = std::max(sd_snap, se_grains);
    std::snprintf(why, sizeof why,
                  "one snapshot; tol = 4 x max(SD over the point's %zu snapshots = %.3g, sampling SE over N grains = "
                  "%.3g) = %.2g%% of the value",
                  snap_means.size(), sd_snap, se_grains, 400 * spread / mean_speed);
    out.golden("mean_speed_over_sqrtT", mean_speed, 0.0, 4 * spread, why);

    if (!common.quiet) {
      std::fprintf(stderr, "%s\n", app::summarize(r).c_str());
      std::fprintf(stderr,
                   "snapshot: strain %g, L %.6g, offset %.17g, packing %.15g, <|v~|/sqrt(T)> = %.4f (grain sd %.3f, "
                   "sampling SE %.3g), over snapshots:",
                   sn.strain, L, off, packing, mean_speed, sd_speed, sd_q / std::sqrt(static_cast<double>(g.size())));
      for (double v : snap_means) std::fprintf(stderr, " %.4f", v);
      std::fprintf(stderr, " (SD %.3g), %zu image disks\n", sd_snap, img.x.size());
    }
    return out.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
}
