// Figure 3 (paircorr): pair correlation g(d), d = |r_ij| / (R_i + R_j), of
// frictionless grains at high density, linear and log scales. The paper: a
// large peak at contact (d = 1), small variation between d = 1 and 3, no
// correlation beyond d = 3 (the material is amorphous). Shown: the densest
// trusted point of the mu = 0 density sweep (cached, shared with figures 6,
// 7, 13), its snapshots in the steady window pooled.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "store/shear_record.hpp"
#include "cli/cli.hpp"
#include "figkit/figure_output.hpp"
#include "figkit/density_sweep_output.hpp"
#include "study/density_sweeps.hpp"
#include "base/error.hpp"
#include "io/table.hpp"
#include "measure/pair_correlation.hpp"

using namespace cdrheo;

namespace {

// Sums groups of `factor` bins: counts and ideal-gas expectations add.
measure::PairCorrelationFeatures coarse_beyond(const measure::PairCorrelation& pc, std::size_t factor, double beyond,
                                               std::vector<double>& d, std::vector<double>& g) {
  d.clear();
  g.clear();
  measure::PairCorrelationFeatures f;
  for (std::size_t k0 = 0; k0 + factor <= pc.bins(); k0 += factor) {
    double c = 0, e = 0;
    for (std::size_t k = k0; k < k0 + factor; ++k) {
      c += pc.counts()[k];
      e += pc.expected()[k];
    }
    const double centre = (static_cast<double>(k0) + 0.5 * static_cast<double>(factor)) * pc.bin();
    d.push_back(centre);
    g.push_back(c / e);
    if (centre > beyond) {
      ++f.bins_beyond;
      if (std::abs(c / e - 1) > f.max_dev_beyond) {
        f.max_dev_beyond = std::abs(c / e - 1);
        f.max_dev_beyond_d = centre;
      }
      f.max_err_beyond = std::max(f.max_err_beyond, std::sqrt(std::max(c, 1.0)) / e);
    }
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig03_paircorr", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    app::SweepSettings s;
    app::add_sweep_options(cli, s);
    double d_max = 5.0, bin = 0.01;
    cli.add_positive("--d-max", d_max, "largest reduced distance histogrammed", "R_i + R_j");
    cli.add_positive("--bin", bin, "histogram bin width", "R_i + R_j");
    cli.parse();
    s.base.seed = common.seed;
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<app::ShearPoint> pts = app::density_sweep(s, false);

    char inputs[256];
    std::snprintf(inputs, sizeof inputs, "N=%zu strain=%g window=[%g,%g] dstrain=%g tol=%g points=%zu bin=%g d_max=%g",
                  s.base.n, s.base.strain, s.base.avg_from, s.base.strain, s.base.shear.dstrain, s.base.shear.tol,
                  pts.size(), bin, d_max);
    app::FigureOutput out(cli, "fig03_paircorr", inputs, CDRHEO_FIGURE_DIR);

    app::SweepOptions so;
    so.cache_dir = s.cache_dir;
    so.threads = app::resolve_threads(common.threads);
    so.quiet = common.quiet;
    so.label = "fig03";
    const app::SweepOutcome o = app::run_sweep(pts, so);
    const auto trusted = app::trusted_points(o);
    if (trusted.empty()) throw Error("no point of the mu = 0 sweep is trusted: nothing to show");
    std::size_t best = trusted.front();
    for (std::size_t k : trusted)
      if (o.results[k].point.nu > o.results[best].point.nu) best = k;
    const app::ShearPointResult& r = o.results[best];
    if (r.snapshots.empty()) throw Error("the chosen sweep point kept no snapshot");

    // Pooled over the snapshots, and one per snapshot for the scatter.
    measure::PairCorrelation pc(d_max, bin);
    std::vector<measure::PairCorrelation> per;
    for (const auto& sn : r.snapshots) {
      pc.add(sn.grains, sn.cell);
      per.emplace_back(d_max, bin).add(sn.grains, sn.cell);
    }
    const auto d = pc.d(), g = pc.g(), ge = pc.g_error();
    const auto f = measure::pair_correlation_features(pc);
    const std::size_t ns = per.size();

    // Snapshot-to-snapshot scatter against counting statistics: over the bins
    // beyond d = 3, the rms of (g_snapshot - g_pooled) / (Poisson error of one
    // snapshot), corrected by sqrt(ns / (ns - 1)) for the pooled mean. About 1
    // if the pair counts are Poisson; the tolerances are scaled by it if larger.
    double chi = 0;
    std::size_t nchi = 0;
    std::vector<double> peaks;
    for (const auto& p : per) {
      const auto gs = p.g(), es = p.g_error();
      for (std::size_t k = 0; k < gs.size(); ++k)
        if (d[k] > 3.0) {
          chi += (gs[k] - g[k]) * (gs[k] - g[k]) / (es[k] * es[k]);
          ++nchi;
        }
      peaks.push_back(measure::pair_correlation_features(p).contact_peak);
    }
    const double noise_ratio = ns > 1 ? std::sqrt(chi / static_cast<double>(nchi) * ns / (ns - 1.0)) : 1.0;
    double pm = 0, psd = 0;
    for (double v : peaks) pm += v / static_cast<double>(ns);
    for (double v : peaks) psd += (v - pm) * (v - pm);
    psd = ns > 1 ? std::sqrt(psd / (ns - 1.0)) : 0.0;
    const double peak_se_snap = psd / std::sqrt(static_cast<double>(ns));

    std::vector<double> dc, gc;
    const auto coarse = coarse_beyond(pc, 10, 3.0, dc, gc);

    const auto hdr = out.header_lines();
    io::write_table(out.file("g.dat"), {"d", "g", "g_err", "counts", "expected"}, {d, g, ge, pc.counts(), pc.expected()},
                    hdr);
    io::write_table(out.file("g_coarse.dat"), {"d", "g"}, {dc, gc}, hdr);
    io::write_table(out.file("features.dat"),
                    {"nu", "mu", "N", "snapshots", "contact_peak", "contact_peak_d", "contact_peak_err",
                     "max_dev_beyond3", "max_dev_beyond3_d", "max_err_beyond3", "coarse_max_dev_beyond3",
                     "coarse_err_beyond3", "bin"},
                    {{r.point.nu}, {r.point.shear.mu}, {static_cast<double>(r.point.n)}, {static_cast<double>(ns)},
                     {f.contact_peak}, {f.contact_peak_d}, {f.contact_peak_err}, {f.max_dev_beyond},
                     {f.max_dev_beyond_d}, {f.max_err_beyond}, {coarse.max_dev_beyond}, {coarse.max_err_beyond}, {bin}},
                    hdr);

    io::H5Writer h5(out.file("fig03_paircorr.h5"));
    io::write_provenance(h5, out.provenance());
    app::write_sweep_h5(h5, "/sweep_mu0", o);
    app::write_shear_point(h5, "/point", r);
    h5.dataset("/g/d", d, "|r_ij| / (R_i + R_j), bin centres");
    h5.dataset("/g/g", g, "dimensionless, 1 for an ideal gas of the same radii");
    h5.dataset("/g/g_err", ge, "counting (Poisson) error sqrt(count) / expected");
    h5.dataset("/g/counts", pc.counts(), "pairs i<j per bin, summed over the snapshots");
    h5.dataset("/g/expected", pc.expected(), "ideal-gas expectation pi((d+h)^2-d^2) S / A, summed over the snapshots");
    h5.attr("/g", "normalisation",
            std::string("E_k = pi ((d_k+h)^2 - d_k^2) / A * sum_{i<j} (R_i+R_j)^2 per snapshot; g = counts / E"));
    h5.attr("/g", "bin", bin);
    h5.attr("/g", "d_max", d_max);
    h5.attr("/g", "snapshots", static_cast<std::int64_t>(ns));
    h5.attr("/g", "nu", r.point.nu);
    h5.attr("/g", "mu", r.point.shear.mu);
    h5.attr("/g", "N", static_cast<std::int64_t>(r.point.n));
    h5.attr("/g", "contact_peak", f.contact_peak);
    h5.attr("/g", "contact_peak_d", f.contact_peak_d);
    h5.attr("/g", "contact_peak_err", f.contact_peak_err);
    h5.attr("/g", "contact_peak_snapshot_sd", psd);
    h5.attr("/g", "max_dev_beyond3", f.max_dev_beyond);
    h5.attr("/g", "max_dev_beyond3_d", f.max_dev_beyond_d);
    h5.attr("/g", "max_err_beyond3", f.max_err_beyond);
    h5.attr("/g", "snapshot_noise_over_poisson_beyond3", noise_ratio);
    h5.dataset("/g_coarse/d", dc, "bin centres, 10 bins pooled");
    h5.dataset("/g_coarse/g", gc, "dimensionless");
    h5.attr("/g_coarse", "max_dev_beyond3", coarse.max_dev_beyond);
    h5.attr("/g_coarse", "max_err_beyond3", coarse.max_err_beyond);
    h5.commit();

    // Golden. Counting errors from the pooled bin counts, scaled up by the
    // measured snapshot scatter when it exceeds Poisson.
    out.golden("nu_shown", r.point.nu, 0.0, 1e-12,
               "exact: the densest trusted point of the mu = 0 sweep (a change means a point lost or gained trust)");
    const double scale = std::max(1.0, noise_ratio);
    const double peak_tol = 4 * std::max(f.contact_peak_err * scale, peak_se_snap);
    char why[320];
    std::snprintf(why, sizeof why,
                  "max g in [0.95,1.05] at d = %.3f, %.0f pairs; tol = 4 x max(sqrt(count)/E = %.3g x noise ratio %.2f, "
                  "snapshot SE %.3g)",
                  f.contact_peak_d, f.contact_peak_count, f.contact_peak_err, scale, peak_se_snap);
    out.golden("contact_peak", f.contact_peak, 0.0, peak_tol, why);
    // max |g - 1| beyond 3 is the extreme of ~200 bins of counting noise: its
    // value moves with the trajectory by about one per-bin error. Tolerance
    // 2 x the largest per-bin counting error there (at d = 3, fewest pairs).
    std::snprintf(why, sizeof why,
                  "extreme of %zu noisy bins (d = %.3f); tol = 2 x largest per-bin error sqrt(count)/E = %.3g x noise "
                  "ratio %.2f",
                  f.bins_beyond, f.max_dev_beyond_d, f.max_err_beyond, scale);
    out.golden("max_abs_g_minus_1_beyond3", f.max_dev_beyond, 0.0, 2 * f.max_err_beyond * scale, why);
    // The same in bins of 10 x the width (20 bins beyond d = 3): noise ten
    // times smaller in variance, so real structure beyond 3 would show here.
    std::snprintf(why, sizeof why,
                  "bins of %g: extreme of %zu bins (d = %.2f); tol = 2 x largest per-bin error %.3g x noise ratio %.2f",
                  10 * bin, coarse.bins_beyond, coarse.max_dev_beyond_d, coarse.max_err_beyond, scale);
    out.golden("max_abs_g_minus_1_beyond3_coarse", coarse.max_dev_beyond, 0.0, 2 * coarse.max_err_beyond * scale, why);

    if (!common.quiet) {
      std::fprintf(stderr, "%s\n", app::summarize(r).c_str());
      std::fprintf(stderr,
                   "g(d) of nu = %.3f (densest trusted of %zu points, %zu trusted), %zu snapshots: contact peak %.4g "
                   "+- %.2g at d = %.3f (%.0f pairs; per-snapshot SD %.3g); max|g-1| beyond 3: %.4g at d = %.3f "
                   "(per-bin error up to %.3g; bins of 0.1: %.4g, error %.3g); snapshot noise / Poisson %.3f\n",
                   r.point.nu, o.results.size(), trusted.size(), ns, f.contact_peak, f.contact_peak_err,
                   f.contact_peak_d, f.contact_peak_count, psd, f.max_dev_beyond, f.max_dev_beyond_d, f.max_err_beyond,
                   coarse.max_dev_beyond, coarse.max_err_beyond, noise_ratio);
    }
    return out.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
}
