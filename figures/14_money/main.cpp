// Figure 14 (money): sigma/p versus gd/sqrt(T) with the steady STZ relation
// gd/sqrt(T) = A [sinh(kappa s) - cosh(kappa s)/(zeta s)], s = sigma/p,
// fitted to the simple-shear points only, separately for each friction of
// the study (the paper's: mu = 0 and 0.4)
// (src/theory/stz.hpp), constrained to 1/zeta >= 0: points without a yield
// stress give the boundary fit A sinh(kappa s) (zeta = inf, theta* = 0) with
// 95% limits on 1/zeta and theta*; profile-likelihood intervals of A, kappa,
// zeta, theta* in the HDF5, tables and log; the incline points (bulk of steady flows) drawn as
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
#include "base/format.hpp"
#include "cli/not_drawn.hpp"

using namespace cdrheo;

namespace {
// The STZ fit of each friction's shear sweep, its incline prediction, the
// tables, HDF5 groups and golden entries.
void analyse(const app::CrossGeometryFigure& f, double alpha_max_nu) {
  std::string why_none;  // why no friction has a fit, if none has
  int fitted = 0;
  for (const app::FrictionRuns& set : f.runs.frictions) {
    const std::string tag = app::friction_tag(set.mu);
    if (set.shear.results.empty()) {
      f.out.not_drawn("mu = " + fmt(set.mu) + ": incline points without a shear sweep, no STZ fit to predict them");
      continue;
    }
    app::StzShearAnalysis a;
    try {
      a = app::analyse_stz_sweep(set.shear, set.mu, alpha_max_nu);
    } catch (const theory::StzFitFailed& e) {  // this friction's shear points are in shear_<tag>.dat
      f.out.not_drawn("mu = " + fmt(set.mu) + ": " + e.what() + ", so no fit, curve or incline prediction");
      why_none += (why_none.empty() ? "" : "; ") + ("mu = " + fmt(set.mu) + ": " + e.what());
      continue;
    }
    ++fitted;
    app::write_stz_h5(f.h5, "/stz_" + tag, a);
    app::write_stz_tables(f.out, tag, a);
    app::golden_sweep_points(f.out, set.shear, {"sigma_over_p", "gd_over_sqrtT", "T_over_p"}, tag);
    std::string summary = app::summarize_stz(a);
    if (!set.incline.points.empty()) {
      const app::StzInclinePrediction pred = app::predict_incline(a, set.incline);
      app::write_incline_prediction(f.out, f.h5, "/stz_incline_" + tag, tag, pred);
      app::golden_incline_sweep(f.out, set.incline, tag, {"sigma_over_p", "gd_over_sqrtT"});
      summary += "\n" + app::summarize_incline_prediction(pred);
    }
    app::golden_stz(f.out, tag, a);
    std::fprintf(stderr, "%s\n", summary.c_str());
  }
  if (fitted == 0)
    throw app::NotDrawn("no friction of the study has an STZ fit to draw (" +
                        (why_none.empty() ? std::string("no shear sweep") : why_none) + ")");
}
}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig14_money", argc, argv, [](app::Cli& cli) {
    app::CrossGeometrySettings s;
    double alpha_max_nu = app::kAlphaFitMaxNu;
    cli.add_range("--alpha-fit-max-nu", alpha_max_nu, 0.0, 0.9,
                  "largest packing fraction in the alpha(nu) fit of the T/p closure", "dimensionless", true, true);
    const auto check = [&](app::CrossGeometrySettings& set) {
      // Fail before the runs if the alpha(nu) fit cannot have its 3 points.
      for (const auto& fr : set.shear.frictions) {
        int n = 0;
        for (double nu : fr.values) n += nu <= alpha_max_nu;
        if (n < 3)
          throw Error("--alpha-fit-max-nu " + std::to_string(alpha_max_nu) +
                      " leaves fewer than 3 packing fractions of the mu = " + fmt(fr.mu) +
                      " shear sweep for the alpha(nu) fit");
      }
    };
    return app::run_cross_geometry_figure(cli, "fig14_money", CDRHEO_FIGURE_DIR, s, check,
                                          [&](const app::CrossGeometryFigure& f) { analyse(f, alpha_max_nu); });
  });
}
