// Figure 13 (alphavspacking): steady alpha versus packing fraction for
// every friction of the study (the paper: mu = 0 and 0.4), with the fit
// alpha = a exp(b nu) for mu = 0 (not drawn without a mu = 0 sweep). The
// paper: exponential for frictionless grains, no obvious form with friction.
#include <cmath>
#include <cstdio>

#include "analysis/alpha_fit.hpp"
#include "figkit/sweep_figure.hpp"
#include "figkit/density_sweep_output.hpp"
#include "io/table.hpp"
#include "theory/exponential_fit.hpp"

using namespace cdrheo;

int main(int argc, char** argv) {
  return app::run_main("fig13_alphavspacking", argc, argv, [](app::Cli& cli) {
    static double fit_max_nu = app::kAlphaFitMaxNu;
    cli.add_range("--fit-max-nu", fit_max_nu, 0.0, 0.9, "largest packing fraction in the exponential fit",
                  "dimensionless", true, true);
    auto fit = [](app::FigureOutput& out, io::H5Writer& h5, const app::DensitySweeps& all) {
      const app::SweepOutcome* mu0 = all.at(0.0);
      if (!mu0) {
        out.not_drawn("the exponential alpha(nu) fit: it is a mu = 0 fit and the study has no mu = 0 sweep");
        return;
      }
      const theory::ExponentialFit f = app::fit_alpha_vs_nu(*mu0, fit_max_nu);
      app::write_alpha_fit(h5, "/fit_mu0", f, fit_max_nu);
      io::write_table(out.file("fit_mu0.dat"), {"a", "a_err", "b", "b_err", "chi2", "dof", "max_nu", "p_value"},
                      {{f.a}, {f.a_err}, {f.b}, {f.b_err}, {f.chi2}, {static_cast<double>(f.dof)}, {fit_max_nu}, {f.p_value}},
                      out.header_lines());
      // Fit parameters follow from the golden alpha values; tolerance from their errors.
      out.golden("fit_b", f.b, 0.0, 4 * f.b_err, "fitted exponent; tol = 4 x its standard error");
      std::fprintf(stderr, "alpha(nu) = %.4g(%.2g) exp(%.4g(%.2g) nu), chi2/dof = %.3g/%d (p = %.2g)\n", f.a, f.a_err,
                   f.b, f.b_err, f.chi2, f.dof, f.p_value);
    };
    return app::run_sweep_figure(cli, {"fig13_alphavspacking", CDRHEO_FIGURE_DIR, {"alpha"}, fit});
  });
}
