// Figure 8 (inclineprofs): packing fraction, granular temperature and
// gamma_dot/sqrt(T) versus height in the pile (mean diameters), steady flow
// of frictionless disks down a rough incline at 12 degrees, H about 50 <D>
// (paper preset; the quick preset has H = 20 <D>). The paper: in the bulk,
// nu is uniform, T linear and gamma_dot/sqrt(T) constant.
//
// Also drawn (fig08_inclineprofs_checks.png/pdf): the velocity profile, the
// stresses from the stress tensor against the weight of the grains above
// (momentum balance), sigma/p against tan(theta), and the flow rate since
// the tilt with the plateau time and the averaging window.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "figkit/incline_tables.hpp"
#include "store/incline_record.hpp"
#include "cli/cli.hpp"
#include "figkit/figure_output.hpp"
#include "figkit/incline_figure.hpp"
#include "io/table.hpp"

using namespace cdrheo;

namespace {
// Seed-to-seed standard deviations of the quick preset's bulk values, seeds
// 1-6 (measured 2026-12-12): nu, sigma/p, sigma/Syy, T/p, gd/sqrt(T), N1,
// Syy/weight. For T/p and gd/sqrt(T) they are about 3x the block-averaging
// SE of one run (slow collective fluctuations of a 20 <D> wide strip: the
// mean flow rate over the averaging window varies by 7% between seeds); for
// Syy/weight the block SE overestimates (the per-block momentum changes
// telescope), so the tolerance is 4 x the larger of the two.
constexpr double kReplicaSD[7] = {0.000516, 0.00187, 0.00193, 0.000812, 0.0178, 0.00414, 0.00166};

void draw(const app::SteadyIncline& run) {
  const app::InclinePoint& pt = run.point;
  const app::InclineResult& r = run.result;
  app::FigureOutput& out = run.out;

  io::H5Writer h5(out.file("fig08_inclineprofs.h5"));
  io::write_provenance(h5, out.provenance());
  app::write_incline_point(h5, "/", r);
  h5.commit();
  const auto hdr = out.header_lines();
  app::write_incline_profiles_table(out.file("profiles.dat"), r, hdr);
  app::write_incline_series_table(out.file("series.dat"), r, hdr);

  // The bulk: its range, means and the linear fit of T, at both ends of the
  // bulk range (two rows, so gnuplot draws the segments).
  const double D = pt.material.mean_diameter();
  const double tan_t = std::tan(pt.incline.theta_deg * std::numbers::pi / 180.0);
  auto two = [](double v) { return std::vector<double>{v, v}; };
  const std::vector<double> yb = {r.bulk_lo / D, r.bulk_hi / D};
  const std::vector<double> Tfit = {r.T_intercept + r.T_slope * r.bulk_lo, r.T_intercept + r.T_slope * r.bulk_hi};
  auto m = [&](const char* k) { return r.bulk.at(k); };
  io::write_table(out.file("bulk.dat"),
                  {"y_over_D", "T_fit", "nu", "nu_err", "gd_over_sqrtT", "gd_over_sqrtT_err", "sigma_over_p",
                   "sigma_over_p_err", "sigma_over_syy", "T_over_p", "T_over_p_err", "tan_theta", "y_surface_over_D",
                   "theta", "mu", "H", "N", "t_steady", "t_avg", "T_fit_rms"},
                  {yb, Tfit, two(m("nu").mean), two(m("nu").error), two(m("gd_over_sqrtT").mean),
                   two(m("gd_over_sqrtT").error), two(m("sigma_over_p").mean), two(m("sigma_over_p").error),
                   two(m("sigma_over_syy").mean), two(m("T_over_p").mean), two(m("T_over_p").error), two(tan_t),
                   two(r.y_surface / D), two(pt.incline.theta_deg), two(pt.incline.mu), two(pt.pile.H_D),
                   two(static_cast<double>(r.pile.n_mobile)), two(r.t_steady), two(pt.t_avg), two(r.T_fit_rms)},
                  hdr);

  // Golden. Grain counts, strip width and the inserted column come from
  // the seeded generator alone: exact (no dynamics yet). Everything after
  // the deposition is chaotic: a 1e-15 change of the settling time step
  // gives another pile (measured), so the flow is golden only through its
  // steady bulk values, with tol = 4 x max(block-averaging SE, the
  // seed-to-seed scatter measured for the quick preset).
  app::golden_pile(out, r);
  const std::map<std::string, double> replica_sd = {
      {"nu", kReplicaSD[0]},           {"sigma_over_p", kReplicaSD[1]}, {"sigma_over_syy", kReplicaSD[2]},
      {"T_over_p", kReplicaSD[3]},     {"gd_over_sqrtT", kReplicaSD[4]}, {"N1", kReplicaSD[5]},
      {"syy_over_weight", kReplicaSD[6]}};
  for (const auto& [k, sd] : replica_sd) {
    const measure::MeanError& me = r.bulk.at(k);
    char why[240];
    std::snprintf(why, sizeof why,
                  "steady bulk mean over %zu blocks; tol = 4 x max(block SE %.3g, seed-to-seed SD %.3g of the quick "
                  "preset)",
                  me.n, me.error, sd);
    out.golden("bulk_" + k, me.mean, 0.0, 4 * std::max(me.error, sd), why);
  }
  if (!run.common.quiet) std::fprintf(stderr, "%s\n", app::summarize(r).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig08_inclineprofs", argc, argv, [](app::Cli& cli) {
    return app::run_steady_incline_figure(cli, "fig08_inclineprofs", CDRHEO_FIGURE_DIR, draw);
  });
}
