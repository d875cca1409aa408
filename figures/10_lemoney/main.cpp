// Figure 10 (lemoney): sigma/p versus gd/sqrt(T) in steady flow, simple
// shear (circles) and the bulk of incline flows (squares, steady angles
// only), one colour per friction of the study (the paper's: mu = 0, open,
// and mu = 0.4, filled). The paper: both
// geometries fall on one curve per friction, that of a yield-stress fluid
// (linear at large gd/sqrt(T), a yield value of sigma/p as gd/sqrt(T) -> 0).
#include "cli/cli.hpp"
#include "figkit/cross_geometry_figure.hpp"
#include "figkit/figure_output.hpp"

using namespace cdrheo;

int main(int argc, char** argv) {
  return app::run_main("fig10_lemoney", argc, argv, [](app::Cli& cli) {
    return app::run_cross_geometry_figure(cli, "fig10_lemoney", CDRHEO_FIGURE_DIR, {}, nullptr, [](const auto& f) {
      // Figure 9 checks nu and T/p of the mu = 0 incline already.
      for (const app::FrictionRuns& r : f.runs.frictions)
        app::golden_incline_sweep(f.out, r.incline, app::friction_tag(r.mu),
                                  r.mu == 0 ? std::vector<std::string>{"sigma_over_p", "gd_over_sqrtT"}
                                            : std::vector<std::string>{"nu", "sigma_over_p", "gd_over_sqrtT", "T_over_p"});
    });
  });
}
