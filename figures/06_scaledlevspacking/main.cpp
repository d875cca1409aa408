// Figure 6 (scaledlevspacking): steady p/gd^2, sigma/gd^2, T/gd^2 and sigma/p
// versus packing fraction, mu = 0 in the paper (a study's [figures] fig06
// entry; every friction's sweep without one). The paper: little change at
// low nu, a large increase above nu = 0.75 where the growth turns faster
// than exponential.
#include "figkit/sweep_figure.hpp"

int main(int argc, char** argv) {
  return cdrheo::app::run_main("fig06_scaledlevspacking", argc, argv, [](cdrheo::app::Cli& cli) {
    return cdrheo::app::run_sweep_figure(
        cli, {"fig06_scaledlevspacking", CDRHEO_FIGURE_DIR,
              {"p_over_gd2", "sigma_over_gd2", "T_over_gd2", "sigma_over_p"}, nullptr});
  });
}
