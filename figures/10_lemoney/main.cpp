// Figure 10 (lemoney): sigma/p versus gd/sqrt(T) in steady flow, simple
// shear (circles) and the bulk of incline flows (squares, steady angles
// only), frictionless (open) and mu = 0.4 (filled). The paper: both
// geometries fall on one curve per friction, that of a yield-stress fluid
// (linear at large gd/sqrt(T), a yield value of sigma/p as gd/sqrt(T) -> 0).
#include "cli/cli.hpp"
#include "figkit/cross_geometry_figure.hpp"
#include "figkit/figure_output.hpp"

using namespace cdrheo;

int main(int argc, char** argv) {
  return app::run_main("fig10_lemoney", argc, argv, [](app::Cli& cli) {
    app::CrossGeometrySettings s;
    s.frictional = true;
    return app::run_cross_geometry_figure(cli, "fig10_lemoney", CDRHEO_FIGURE_DIR, s, nullptr, [](const auto& f) {
      app::golden_incline_sweep(f.out, f.runs.incline_mu0, "mu0", {"sigma_over_p", "gd_over_sqrtT"});
      app::golden_incline_sweep(f.out, f.runs.incline_muf, app::friction_tag(f.settings.incline.mu_frictional),
                                {"nu", "sigma_over_p", "gd_over_sqrtT", "T_over_p"});
    });
  });
}
