// Figure 11 (alphavsshear): alpha from the energy balance
// phi dT/dt = sigma gamma_dot - alpha T^{3/2} / <R> versus strain at nu = 0.8,
// mu = 0. The paper: alpha varies at first and is constant after a strain of
// about 0.04. Rows every 5 steps resolve that transient.
#include "figkit/shear_figure.hpp"

int main(int argc, char** argv) {
  return cdrheo::app::run_main("fig11_alphavsshear", argc, argv, [](cdrheo::app::Cli& cli) {
    return cdrheo::app::run_single_shear_figure(
        cli, {"fig11_alphavsshear", CDRHEO_FIGURE_DIR, {"alpha", "T_over_gd2"}, {"alpha"}, 5});
  });
}
