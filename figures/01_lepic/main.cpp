// Figure 1 (lepic): snapshot of the sheared Lees-Edwards cell in steady
// state. The paper: each grain has a mean velocity gamma_dot y along x; the
// centre of the cell is x = y = 0. Shown: the last snapshot of the mu = 0
// sweep point at nu = 0.80 (the cached point figures 6, 7 and 13 use), disks
// to scale coloured by the fluctuating speed |v~ - <v~>| / sqrt(T), the
// primitive cell, and bands of the images just above (shifted by +offset)
// and below (-offset) as they would appear (figkit/lees_edwards_picture.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/snapshot_speeds.hpp"
#include "base/error.hpp"
#include "figkit/lees_edwards_picture.hpp"
#include "figkit/snapshot_figure.hpp"
#include "io/table.hpp"
#include "measure/mechanics.hpp"
#include "store/shear_record.hpp"

using namespace cdrheo;

namespace {

void write_tables(const app::SnapshotFigure& f, const app::Snapshot& sn, const app::LeesEdwardsPicture& pic,
                  double band, double mean_speed) {
  const auto hdr = f.out.header_lines();
  const app::CellDisks &prim = pic.primitive, &img = pic.images;
  io::write_table(f.out.file("grains.dat"), {"x", "y", "r", "speed_over_sqrtT", "source"},
                  {prim.x, prim.y, prim.r, prim.value, prim.source}, hdr);
  io::write_table(f.out.file("images.dat"), {"x", "y", "r", "speed_over_sqrtT", "side", "source"},
                  {img.x, img.y, img.r, img.value, img.side, img.source}, hdr);
  const double L = sn.cell.L(), off = sn.cell.offset();
  const std::vector<double> cx = {-L / 2, L / 2, L / 2, -L / 2, -L / 2}, cy = {-L / 2, -L / 2, L / 2, L / 2, -L / 2};
  auto rep = [](double v) { return std::vector<double>(5, v); };
  io::write_table(f.out.file("cell.dat"),
                  {"x", "y", "L", "offset_folded", "band", "strain", "nu", "mu", "N", "edge_above", "edge_below",
                   "mean_speed", "trusted"},
                  {cx, cy, rep(L), rep(off >= L / 2 ? off - L : off), rep(band * L), rep(sn.strain), rep(f.point.nu),
                   rep(f.point.shear.mu), rep(static_cast<double>(sn.grains.size())), rep(pic.edge_above),
                   rep(pic.edge_below), rep(mean_speed), rep(f.source.distrust.empty() ? 1.0 : 0.0)},
                  hdr);
}

void write_h5(const app::SnapshotFigure& f, const app::Snapshot& sn, const app::CellDisks& img, double band,
              const app::SnapshotSpeeds& s) {
  const Grains& g = sn.grains;
  io::H5Writer h5(f.out.file("fig01_lepic.h5"));
  io::write_provenance(h5, f.out.provenance());
  app::write_shear_point(h5, "/point", f.source.result);
  h5.attr("/snapshot", "strain", sn.strain);
  h5.attr("/snapshot", "L", sn.cell.L());
  h5.attr("/snapshot", "offset", sn.cell.offset());
  h5.attr("/snapshot", "packing_fraction", total_disk_area(g) / sn.cell.area());
  h5.attr("/snapshot", "T", s.T);
  h5.attr("/snapshot", "mean_speed_over_sqrtT", s.mean);
  h5.attr("/snapshot", "sd_speed_over_sqrtT", s.sd);
  h5.attr("/snapshot", "trusted", static_cast<std::int64_t>(f.source.distrust.empty()));
  h5.attr("/snapshot", "distrust_reason", f.source.distrust);
  h5.dataset("/snapshot/x", g.x, "length");
  h5.dataset("/snapshot/y", g.y, "length");
  h5.dataset("/snapshot/vx", g.vx, "length/time, peculiar");
  h5.dataset("/snapshot/vy", g.vy, "length/time, peculiar");
  h5.dataset("/snapshot/w", g.w, "1/time, about -gamma_dot/2");
  h5.dataset("/snapshot/r", g.r, "length");
  h5.dataset("/snapshot/speed_over_sqrtT", s.speed, "dimensionless, |v~ - <v~>| / sqrt(T), T translational");
  h5.dataset("/images/x", img.x, "length");
  h5.dataset("/images/y", img.y, "length");
  h5.dataset("/images/r", img.r, "length");
  h5.dataset("/images/side", img.side, "+1 image above (x + offset), -1 image below (x - offset)");
  h5.dataset("/images/source", img.source, "index of the grain in /snapshot");
  h5.attr("/images", "band", band * sn.cell.L());
  h5.dataset("/speed_over_snapshots/strain", s.snap_strain, "strain");
  h5.dataset("/speed_over_snapshots/mean_speed_over_sqrtT", s.snap_means, "dimensionless");
  h5.attr("/speed_over_snapshots", "sd_of_means", s.sd_snap);
  h5.commit();
}

// Packing fraction and offset are exact functions of the stored
// configuration. The offset advances by dstrain * L per step and is reduced
// into [0, L); after a whole strain it is 0 up to accumulated round-off,
// which can land just below L: the golden value is the offset folded into
// [-L/2, L/2), with an absolute round-off tolerance. The mean speed ratio
// of one snapshot scatters between snapshots: tolerance 4 x the larger of
// the measured snapshot-to-snapshot standard deviation and the one-snapshot
// sampling error of the ratio (grains taken as independent, delta method).
void golden(app::FigureOutput& out, const app::ShearPointResult& r, const app::Snapshot& sn,
            const app::SnapshotSpeeds& s) {
  const double L = sn.cell.L(), off = sn.cell.offset();
  out.golden_exact("packing_fraction", total_disk_area(sn.grains) / sn.cell.area(), 1e-12,
                   "sum pi r^2 / L^2 of the stored snapshot");
  char why[320];
  std::snprintf(why, sizeof why,
                "exact: offset at strain %g folded into [-L/2, L/2), L = %.6g; abs tol 1e-9 L covers the round-off of "
                "%lld offset increments",
                sn.strain, L, static_cast<long long>(r.steps));
  out.golden("offset_folded", off >= L / 2 ? off - L : off, 1e-12, 1e-9 * L, why);
  const double spread = std::max(s.sd_snap, s.se_grains);
  std::snprintf(why, sizeof why,
                "one snapshot; tol = 4 x max(SD over the point's %zu snapshots = %.3g, sampling SE over N grains = "
                "%.3g) = %.2g%% of the value",
                s.snap_means.size(), s.sd_snap, s.se_grains, 400 * spread / s.mean);
  out.golden("mean_speed_over_sqrtT", s.mean, 0.0, 4 * spread, why);
}

void draw(const app::SnapshotFigure& f, double band, int snapshot) {
  const app::ShearPointResult& r = f.source.result;
  if (snapshot >= static_cast<int>(r.snapshots.size()))
    throw Error("--snapshot " + std::to_string(snapshot) + ": the point kept only " +
                std::to_string(r.snapshots.size()) + " snapshots");
  const app::Snapshot& sn = snapshot < 0 ? r.snapshots.back() : r.snapshots[static_cast<std::size_t>(snapshot)];
  const app::SnapshotSpeeds s = app::snapshot_speeds(r, sn);
  const app::LeesEdwardsPicture pic = app::lees_edwards_picture(sn.grains, sn.cell, s.speed, band);
  write_tables(f, sn, pic, band, s.mean);
  write_h5(f, sn, pic.images, band, s);
  golden(f.out, r, sn, s);
  if (f.common.quiet) return;
  std::fprintf(stderr, "%s\n", app::summarize(r).c_str());
  std::fprintf(stderr,
               "snapshot: strain %g, L %.6g, offset %.17g, packing %.15g, <|v~|/sqrt(T)> = %.4f (grain sd %.3f, "
               "sampling SE %.3g), over snapshots:",
               sn.strain, sn.cell.L(), sn.cell.offset(), total_disk_area(sn.grains) / sn.cell.area(), s.mean, s.sd,
               s.se_grains);
  for (double v : s.snap_means) std::fprintf(stderr, " %.4f", v);
  std::fprintf(stderr, " (SD %.3g), %zu image disks\n", s.sd_snap, pic.images.x.size());
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig01_lepic", argc, argv, [](app::Cli& cli) {
    double band = 0.15;
    int snapshot = -1;
    app::SnapshotFigureSpec spec{"fig01_lepic", CDRHEO_FIGURE_DIR,
                                 "packing fraction shown (the nearest point of the figure's first friction sweep, mu = 0 in the paper's study)"};
    spec.add_options = [&](app::Cli& c) {
      c.add_range("--band", band, 0.0, 0.5, "height of the image bands drawn above and below the cell", "L", true);
      c.add_count("--snapshot", snapshot, -1,
                  "which of the point's snapshots to draw (0 = first of the steady window, -1 = the last)");
    };
    spec.inputs = [&] {
      char s[64];
      std::snprintf(s, sizeof s, " band=%g", band);
      return std::string(s);
    };
    return app::run_snapshot_figure(cli, spec, [&](const app::SnapshotFigure& f) { draw(f, band, snapshot); });
  });
}
