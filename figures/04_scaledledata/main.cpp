// Figure 4 (scaledledata): p / gamma_dot^2 versus strain at nu = 0.8, mu = 0,
// for gamma_dot = 1e-2 and 1e2. The hard-disk invariance says the two traces
// coincide; with dt*gamma_dot fixed they start identical to round-off and
// drift apart only through chaos, which this driver measures.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "figkit/shear_tables.hpp"
#include "store/shear_record.hpp"
#include "cli/cli.hpp"
#include "figkit/figure_output.hpp"
#include "study/shear_options.hpp"
#include "run/shear_point.hpp"
#include "io/table.hpp"

using namespace cdrheo;

int main(int argc, char** argv) {
  return app::run_main("fig04_scaledledata", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    app::ShearPoint pt;
    app::add_shear_options(cli, pt);
    cli.remove("--gamma-dot");  // the two rates are this figure's own options
    double gd_low = 1e-2, gd_high = 1e2;
    cli.add_positive("--gamma-dot-low", gd_low, "shear rate of the top panel", "1/time");
    cli.add_positive("--gamma-dot-high", gd_high, "shear rate of the bottom panel", "1/time");
    cli.parse();
    app::finish_shear_options(common, pt);
    const auto t0 = std::chrono::steady_clock::now();

    char inputs[256];
    std::snprintf(inputs, sizeof inputs, "N=%zu nu=%g mu=%g dstrain=%g tol=%g strain=%g gd=%g,%g", pt.n, pt.nu,
                  pt.shear.mu, pt.shear.dstrain, pt.shear.tol, pt.strain, gd_low, gd_high);
    app::FigureOutput out(cli, "fig04_scaledledata", inputs, CDRHEO_FIGURE_DIR);
    out.plot_value("nu", pt.nu);
    out.plot_value("mu", pt.shear.mu);

    app::ShearPoint lo = pt, hi = pt;
    lo.shear.gamma_dot = gd_low;
    hi.shear.gamma_dot = gd_high;
    const auto rl = app::run_shear_point(lo, "fig04 gd=low", common.quiet);
    const auto rh = app::run_shear_point(hi, "fig04 gd=high", common.quiet);

    // Collapse: relative difference of p/gd^2 between the two runs, row by row.
    const std::size_t rows = std::min(rl.series.rows(), rh.series.rows());
    std::vector<double> strain(rows), rel(rows);
    double first_percent = -1;
    for (std::size_t k = 0; k < rows; ++k) {
      const double a = rl.series.p[k] / (gd_low * gd_low), b = rh.series.p[k] / (gd_high * gd_high);
      strain[k] = rl.series.strain[k];
      rel[k] = std::abs(a - b) / std::abs(a);
      if (first_percent < 0 && rel[k] > 1e-2) first_percent = strain[k];
    }

    io::H5Writer h5(out.file("fig04_scaledledata.h5"));
    io::write_provenance(h5, out.provenance());
    app::write_shear_point(h5, "/gd_low", rl);
    app::write_shear_point(h5, "/gd_high", rh);
    h5.dataset("/collapse/strain", strain);
    h5.dataset("/collapse/rel_diff_p_over_gd2", rel);
    h5.attr("/collapse", "first_strain_above_1pct", first_percent);
    const auto& pl = rl.steady.at("p_over_gd2");
    const auto& ph = rh.steady.at("p_over_gd2");
    const double sep = std::abs(pl.mean - ph.mean) / std::hypot(pl.error, ph.error);
    h5.attr("/collapse", "steady_difference_in_error_bars", sep);
    h5.commit();

    const auto hdr = out.header_lines();
    app::write_shear_table(out.file("low.dat"), rl, hdr);
    app::write_shear_table(out.file("high.dat"), rh, hdr);
    io::write_table(out.file("collapse.dat"), {"strain", "rel_diff"}, {strain, rel}, hdr);

    // Golden: early exact values, tolerance 100 x the measured low/high
    // difference at that strain (round-off as amplified by the dynamics).
    for (double s : {0.01, 0.02, 0.05}) {
      const auto k = static_cast<std::size_t>(std::lower_bound(strain.begin(), strain.end(), s - 1e-12) - strain.begin());
      if (k >= rows) continue;
      const double tol = std::max(1e-12, 100 * rel[k]);
      char key[64], why[160];
      std::snprintf(key, sizeof key, "p_over_gd2_low_at_%g", strain[k]);
      std::snprintf(why, sizeof why, "tol = 100 x measured gd-low/gd-high difference %.2g (floor 1e-12)", rel[k]);
      out.golden_exact(key, rl.series.p[k] / (gd_low * gd_low), tol, why);
    }
    out.golden_steady("p_over_gd2_low_mean", pl);
    out.golden_steady("p_over_gd2_high_mean", ph);
    std::fprintf(stderr, "%s\n%s\ncollapse: first strain with >1%% difference %g, steady means differ by %.2f error bars\n",
                 app::summarize(rl).c_str(), app::summarize(rh).c_str(), first_percent, sep);
    return out.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
}
