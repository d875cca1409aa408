// Figure 5 (soverpandeoversqrtTvsshear): the three invariants sigma/p,
// gamma_dot/sqrt(T) and T/p versus strain at nu = 0.8, mu = 0. The paper:
// steady by a strain of about 0.5; sigma/p and T/p fluctuate much more than
// gamma_dot/sqrt(T).
#include "figkit/shear_figure.hpp"

int main(int argc, char** argv) {
  return cdrheo::app::run_main("fig05_soverpandeoversqrtTvsshear", argc, argv, [](cdrheo::app::Cli& cli) {
    return cdrheo::app::run_single_shear_figure(
        cli, {"fig05_soverpandeoversqrtTvsshear", CDRHEO_FIGURE_DIR, {"sigma_over_p", "gd_over_sqrtT", "T_over_p"},
              {"sigma_over_p", "gd_over_sqrtT", "T_over_p"}, 10});
  });
}
