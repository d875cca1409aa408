// Figure 3 (paircorr): pair correlation g(d), d = |r_ij| / (R_i + R_j), of
// frictionless grains at high density, linear and log scales. The paper: a
// large peak at contact (d = 1), small variation between d = 1 and 3, no
// correlation beyond d = 3 (the material is amorphous). Shown: the densest
// trusted point of the mu = 0 density sweep (cached, shared with figures 6,
// 7, 13), its snapshots in the steady window pooled
// (analysis/point_pair_correlation.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/point_pair_correlation.hpp"
#include "base/error.hpp"
#include "cli/cli.hpp"
#include "cli/not_drawn.hpp"
#include "figkit/density_sweep_output.hpp"
#include "figkit/figure_output.hpp"
#include "figkit/pair_correlation_output.hpp"
#include "run/relaxation_window.hpp"
#include "store/shear_record.hpp"
#include "study/density_sweeps.hpp"

using namespace cdrheo;

namespace {

// The densest trusted point of the sweep.
const app::ShearPointResult& densest_trusted(const app::SweepOutcome& o) {
  const auto trusted = app::trusted_points(o);
  if (trusted.empty()) throw Error("no point of the sweep is trusted: nothing to show");
  std::size_t best = trusted.front();
  for (std::size_t k : trusted)
    if (o.results[k].point.nu > o.results[best].point.nu) best = k;
  if (o.results[best].snapshots.empty()) throw Error("the chosen sweep point kept no snapshot");
  return o.results[best];
}

// Counting errors from the pooled bin counts, scaled up by the measured
// snapshot scatter when it exceeds Poisson. max |g - 1| beyond 3 is the
// extreme of ~200 bins of counting noise: its value moves with the
// trajectory by about one per-bin error, so its tolerance is 2 x the largest
// per-bin counting error there (at d = 3, fewest pairs). The same in bins of
// 10 x the width (20 bins beyond d = 3): noise ten times smaller in
// variance, so real structure beyond 3 would show there.
void golden(app::FigureOutput& out, const app::ShearPointResult& r, const app::PointPairCorrelation& a) {
  const auto& f = a.features;
  out.golden("nu_shown", r.point.nu, 0.0, 1e-12,
             "exact: the densest trusted point of the mu = 0 sweep (a change means a point lost or gained trust)");
  const double scale = std::max(1.0, a.noise_ratio);
  const double peak_tol = 4 * std::max(f.contact_peak_err * scale, a.peak_se);
  char why[320];
  std::snprintf(why, sizeof why,
                "max g in [0.95,1.05] at d = %.3f, %.0f pairs; tol = 4 x max(sqrt(count)/E = %.3g x noise ratio %.2f, "
                "snapshot SE %.3g)",
                f.contact_peak_d, f.contact_peak_count, f.contact_peak_err, scale, a.peak_se);
  out.golden("contact_peak", f.contact_peak, 0.0, peak_tol, why);
  std::snprintf(why, sizeof why,
                "extreme of %zu noisy bins (d = %.3f); tol = 2 x largest per-bin error sqrt(count)/E = %.3g x noise "
                "ratio %.2f",
                f.bins_beyond, f.max_dev_beyond_d, f.max_err_beyond, scale);
  out.golden("max_abs_g_minus_1_beyond3", f.max_dev_beyond, 0.0, 2 * f.max_err_beyond * scale, why);
  std::snprintf(why, sizeof why,
                "bins of %g: extreme of %zu bins (d = %.2f); tol = 2 x largest per-bin error %.3g x noise ratio %.2f",
                10 * a.pooled.bin(), a.coarse.bins_beyond, a.coarse.max_dev_beyond_d, a.coarse.max_err_beyond, scale);
  out.golden("max_abs_g_minus_1_beyond3_coarse", a.coarse.max_dev_beyond, 0.0, 2 * a.coarse.max_err_beyond * scale,
             why);
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig03_paircorr", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    app::SweepSettings s;
    app::add_sweep_options(cli, s);
    cli.remove("--replicas");  // g(d) of one run's configurations per density
    double d_max = 5.0, bin = 0.01;
    cli.add_positive("--d-max", d_max, "largest reduced distance histogrammed", "R_i + R_j");
    cli.add_positive("--bin", bin, "histogram bin width", "R_i + R_j");
    cli.parse();
    s.base.seed = common.seed;
    const auto t0 = std::chrono::steady_clock::now();
    if (s.frictions.empty()) throw app::NotDrawn("the study gives this figure no shear densities");
    const double mu = s.frictions.front().mu;  // the paper's: mu = 0
    const std::vector<app::ShearPoint> pts = app::density_sweep(s, mu);

    char inputs[400];
    std::snprintf(inputs, sizeof inputs, "N=%zu %s dstrain=%g tol=%g points=%zu bin=%g d_max=%g", s.base.n,
                  app::window_text(s.base).c_str(), s.base.shear.dstrain, s.base.shear.tol,
                  pts.size(), bin, d_max);
    app::FigureOutput out(cli, "fig03_paircorr", inputs, CDRHEO_FIGURE_DIR);

    const app::SweepOutcome o = app::run_sweep(pts, app::sweep_run_options(s, common, "fig03"));
    const app::ShearPointResult& r = densest_trusted(o);
    const app::PointPairCorrelation a = app::point_pair_correlation(r, d_max, bin);

    app::write_pair_correlation_tables(out, r, a);
    io::H5Writer h5(out.file("fig03_paircorr.h5"));
    io::write_provenance(h5, out.provenance());
    app::write_sweep_h5(h5, "/sweep_" + app::friction_tag(mu), o);
    app::write_shear_point(h5, "/point", r);
    app::write_pair_correlation_h5(h5, "/g", r, a);
    h5.commit();
    golden(out, r, a);
    if (!common.quiet) {
      const auto& f = a.features;
      std::fprintf(stderr, "%s\n", app::summarize(r).c_str());
      std::fprintf(stderr,
                   "g(d) of nu = %.3f (densest trusted of %zu points, %zu trusted), %zu snapshots: contact peak %.4g "
                   "+- %.2g at d = %.3f (%.0f pairs; per-snapshot SD %.3g); max|g-1| beyond 3: %.4g at d = %.3f "
                   "(per-bin error up to %.3g; bins of 0.1: %.4g, error %.3g); snapshot noise / Poisson %.3f\n",
                   r.point.nu, o.results.size(), app::trusted_points(o).size(), a.snapshots, f.contact_peak,
                   f.contact_peak_err, f.contact_peak_d, f.contact_peak_count, a.peak_sd, f.max_dev_beyond,
                   f.max_dev_beyond_d, f.max_err_beyond, a.coarse.max_dev_beyond, a.coarse.max_err_beyond,
                   a.noise_ratio);
    }
    return out.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
}
