// Figure 14 (money): sigma/p versus gd/sqrt(T) with the steady STZ relation
// gd/sqrt(T) = A [sinh(kappa s) - cosh(kappa s)/(zeta s)], s = sigma/p,
// fitted to the simple-shear points only, separately for mu = 0 and 0.4
// (src/theory/stz.hpp), constrained to 1/zeta >= 0: points without a yield
// stress give the boundary fit A sinh(kappa s) (zeta = inf, theta* = 0) with
// 95% limits on 1/zeta and theta*; the incline points (bulk of steady flows) drawn as
// predictions, with their distance from the curve in error bars and the
// predicted repose angle against the incline's steady range. Also the
// energy-balance closure: T/p predicted with alpha(nu) of figure 13 (second plot).
#include <cstdio>

#include "figkit/stz_output.hpp"
#include "analysis/alpha_fit.hpp"
#include "figkit/cross_geometry_figure.hpp"
#include "analysis/stz_analysis.hpp"
#include "figkit/sweep_figure.hpp"
#include "base/error.hpp"

using namespace cdrheo;

namespace {
// The STZ fit of each friction's shear sweep, its incline prediction, the
// tables, HDF5 groups and golden entries.
void analyse(const app::CrossGeometryFigure& f, double alpha_max_nu) {
  const app::CrossGeometryRuns& r = f.runs;
  const double mu_f = f.settings.shear.mu_frictional;
  const std::string tag_f = app::friction_tag(mu_f);
  const struct {
    const app::SweepOutcome& shear;
    const app::InclineSweepOutcome& incline;
    double mu;
    std::string tag;
  } sets[] = {{r.shear_mu0, r.incline_mu0, 0.0, "mu0"}, {r.shear_muf, r.incline_muf, mu_f, tag_f}};
  for (const auto& set : sets) {
    const app::StzShearAnalysis a = app::analyse_stz_sweep(set.shear, set.mu, alpha_max_nu);
    app::write_stz_h5(f.h5, std::string("/stz_") + set.tag, a);
    app::write_stz_tables(f.out, set.tag, a);
    const app::StzInclinePrediction pred = app::predict_incline(a, set.incline);
    app::write_incline_prediction(f.out, f.h5, std::string("/stz_incline_") + set.tag, set.tag, pred);
    app::golden_sweep_points(f.out, set.shear, {"sigma_over_p", "gd_over_sqrtT", "T_over_p"}, set.tag);
    app::golden_incline_sweep(f.out, set.incline, set.tag, {"sigma_over_p", "gd_over_sqrtT"});
    app::golden_stz(f.out, set.tag, a);
    std::fprintf(stderr, "%s\n%s\n", app::summarize_stz(a).c_str(), app::summarize_incline_prediction(pred).c_str());
  }
}
}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig14_money", argc, argv, [](app::Cli& cli) {
    app::CrossGeometrySettings s;
    s.frictional = true;
    double alpha_max_nu = app::kAlphaFitMaxNu;
    cli.add_range("--alpha-fit-max-nu", alpha_max_nu, 0.0, 0.9,
                  "largest packing fraction in the alpha(nu) fit of the T/p closure", "dimensionless", true, true);
    const auto check = [&](app::CrossGeometrySettings& set) {
      // Fail before the runs if the alpha(nu) fit cannot have its 3 points.
      for (const auto* nus : {&set.shear.nu_frictionless, &set.shear.nu_frictional}) {
        int n = 0;
        for (double nu : *nus) n += nu <= alpha_max_nu;
        if (n < 3)
          throw Error("--alpha-fit-max-nu " + std::to_string(alpha_max_nu) +
                      " leaves fewer than 3 packing fractions of a shear sweep for the alpha(nu) fit");
      }
    };
    return app::run_cross_geometry_figure(cli, "fig14_money", CDRHEO_FIGURE_DIR, s, check,
                                          [&](const app::CrossGeometryFigure& f) { analyse(f, alpha_max_nu); });
  });
}
