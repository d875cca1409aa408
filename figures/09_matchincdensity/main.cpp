// Figure 9 (matchincdensity): bulk sigma/p, gd/sqrt(T) and T/p versus
// packing fraction for frictionless disks, incline (squares, steady angles
// only) against simple shear (circles, the mu = 0 density sweep). The paper:
// both geometries fall on the same curves, the incline reaching higher nu.
//
// Each steady incline point's distance from the shear curve in combined
// error bars (curve_distance.hpp: the shear data interpolated linearly at
// the incline nu; the incline error, the interpolated shear error and the
// slope times the incline's nu error in quadrature) goes to the HDF5
// (/distance), distance.dat and the plot's key.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "cli/cli.hpp"
#include "cli/not_drawn.hpp"
#include "figkit/cross_geometry_figure.hpp"
#include "analysis/curve_distance.hpp"
#include "figkit/figure_output.hpp"
#include "io/table.hpp"

using namespace cdrheo;

namespace {
const std::vector<std::string> kQuantities = {"sigma_over_p", "gd_over_sqrtT", "T_over_p"};
// Incline points beyond the shear range by up to this much nu are compared
// with the extrapolated end segment (flagged); farther ones are not compared.
constexpr double kMaxExtrapolation = 0.01;

// Distances of the steady incline points from the shear curves: distance.dat,
// /distance in the HDF5 and the plot's key (keys.gp).
void write_distances(const app::CrossGeometryFigure& f) {
  const app::FrictionRuns& r = *f.runs.at(0.0);
  app::FigureOutput& out = f.out;
  io::H5Writer& h5 = f.h5;
  const auto steady = r.incline.steady_points();
  std::vector<std::string> names = {"theta_deg", "nu", "nu_err"};
  std::vector<std::vector<double>> cols(3);
  for (std::size_t k : steady) {
    const auto& p = r.incline.points[k];
    cols[0].push_back(p.theta_deg);
    cols[1].push_back(p.bulk.at("nu").mean);
    cols[2].push_back(p.bulk.at("nu").error);
  }
  std::ofstream keys(out.file("keys.gp"));
  std::vector<std::string> summary;
  for (const auto& q : kQuantities) {
    const app::Curve curve = app::shear_curve(r.shear, q);
    std::vector<double> inc, inc_err, sh, sh_err, comb, z, extra;
    std::string key_text;
    double max_abs = 0, chi2 = 0;
    int compared = 0;
    for (std::size_t k : steady) {
      const auto& p = r.incline.points[k];
      const auto d = app::distance_to_curve(curve, p.bulk.at("nu").mean, p.bulk.at("nu").error, p.bulk.at(q).mean,
                                            p.bulk.at(q).error, kMaxExtrapolation);
      inc.push_back(p.bulk.at(q).mean);
      inc_err.push_back(p.bulk.at(q).error);
      sh.push_back(d.curve);
      sh_err.push_back(d.curve_err);
      comb.push_back(d.combined_err);
      z.push_back(d.z);
      extra.push_back(d.outside ? 2.0 : (d.extrapolated ? 1.0 : 0.0));
      char item[64];
      if (d.outside)
        std::snprintf(item, sizeof item, "%s%g°: beyond shear", key_text.empty() ? "" : ", ", p.theta_deg);
      else
        std::snprintf(item, sizeof item, "%s%g°: %+.1f%s", key_text.empty() ? "" : ", ", p.theta_deg, d.z,
                      d.extrapolated ? "*" : "");
      key_text += item;
      if (!d.outside) {
        max_abs = std::max(max_abs, std::abs(d.z));
        chi2 += d.z * d.z;
        ++compared;
      }
    }
    for (auto* v : {&inc, &inc_err, &sh, &sh_err, &comb, &z, &extra}) cols.push_back(*v);
    for (const char* suffix : {"", "_err", "_shear", "_shear_err", "_combined_err", "_z", "_extrapolated"})
      names.push_back(q + suffix);
    const std::string g = "/distance/" + q;
    h5.dataset(g + "/theta_deg", cols[0]);
    h5.dataset(g + "/incline", inc);
    h5.dataset(g + "/shear_interpolated", sh);
    h5.dataset(g + "/shear_interpolated_err", sh_err);
    h5.dataset(g + "/combined_err", comb);
    h5.dataset(g + "/z", z, "(incline - shear) / combined error");
    h5.dataset(g + "/extrapolated", extra, "0 inside the shear range, 1 extrapolated, 2 beyond (not compared)");
    h5.attr(g, "max_abs_z", max_abs);
    h5.attr(g, "chi2", chi2);
    h5.attr(g, "compared", static_cast<std::int64_t>(compared));
    keys << "key_" << q << " = \"" << (key_text.empty() ? "no steady incline point" : key_text) << "\"\n";
    char line[160];
    std::snprintf(line, sizeof line, "%s: %d incline points compared, max |z| = %.2f, chi2 = %.2f", q.c_str(),
                  compared, max_abs, chi2);
    summary.push_back(line);
    if (!f.common.quiet) std::fprintf(stderr, "[fig09] %s (z = %s)\n", line, key_text.c_str());
  }
  h5.attr("/distance", "max_extrapolation_nu", kMaxExtrapolation);
  h5.attr("/distance", "method",
          "shear sweep interpolated linearly in nu at the incline nu; z = (incline - shear) / sqrt(incline_err^2 + "
          "shear_err^2 + (slope nu_err)^2); '*' in the key: extrapolated end segment");
  auto hdr = out.header_lines();
  hdr.insert(hdr.end(), summary.begin(), summary.end());
  hdr.push_back("extrapolated: 0 inside the shear range, 1 extrapolated (<= 0.01 in nu), 2 beyond (not compared)");
  io::write_table(out.file("distance.dat"), names, cols, hdr);
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig09_matchincdensity", argc, argv, [](app::Cli& cli) {
    app::CrossGeometrySettings s;
    s.frictionless_only = true;
    const auto need_mu0 = [](app::CrossGeometrySettings& set) {
      if (set.shear.frictions.empty() || set.incline.frictions.empty())
        throw app::NotDrawn("figure 9 compares the mu = 0 incline with the mu = 0 shear sweep: the study needs a mu = 0 "
                       "[[friction]] entry with densities and angles");
    };
    return app::run_cross_geometry_figure(cli, "fig09_matchincdensity", CDRHEO_FIGURE_DIR, s, need_mu0,
                                          [](const app::CrossGeometryFigure& f) {
                                            write_distances(f);
                                            app::golden_incline_sweep(
                                                f.out, f.runs.at(0.0)->incline, "mu0",
                                                {"nu", "sigma_over_p", "gd_over_sqrtT", "T_over_p"});
                                          });
  });
}
