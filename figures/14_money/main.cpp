// Figure 14 (money): sigma/p versus gd/sqrt(T) with the steady STZ relation
// gd/sqrt(T) = A [sinh(kappa s) - cosh(kappa s)/(zeta s)], s = sigma/p,
// fitted to the simple-shear points only, separately for mu = 0 and 0.4
// (src/theory/stz.hpp). Also the energy-balance closure: T/p predicted from
// alpha(nu) of figure 13 against the measured T/p (second plot).
#include <cstdio>

#include "app/alpha_fit.hpp"
#include "app/stz_analysis.hpp"
#include "app/sweep_figure.hpp"

using namespace cdrheo;

int main(int argc, char** argv) {
  return app::run_main("fig14_money", argc, argv, [](app::Cli& cli) {
    static double alpha_max_nu = app::kAlphaFitMaxNu;
    cli.add_range("--alpha-fit-max-nu", alpha_max_nu, 0.0, 0.9,
                  "largest packing fraction in the alpha(nu) fit of the T/p closure", "dimensionless", true, true);
    auto analyse = [](app::FigureOutput& out, io::H5Writer& h5, const app::SweepOutcome& mu0,
                      const app::SweepOutcome* muf) {
      const std::pair<const app::SweepOutcome*, const char*> sweeps[] = {{&mu0, "mu0"}, {muf, "mu0.4"}};
      for (const auto& [sweep, tag] : sweeps) {
        const double mu = sweep->results.empty() ? 0.0 : sweep->results.front().point.shear.mu;
        const app::StzShearAnalysis a = app::analyse_stz_sweep(*sweep, mu, alpha_max_nu);
        app::write_stz_h5(h5, std::string("/stz_") + tag, a);
        app::write_stz_tables(out, tag, a);
        app::golden_stz(out, tag, a);
        std::fprintf(stderr, "%s\n", app::summarize_stz(a).c_str());
      }
    };
    return app::run_sweep_figure(
        cli, {"fig14_money", CDRHEO_FIGURE_DIR, true, {"sigma_over_p", "gd_over_sqrtT", "T_over_p"}, analyse});
  });
}
