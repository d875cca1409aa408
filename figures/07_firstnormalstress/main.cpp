// Figure 7 (firstnormalstress): first normal stress difference
// N1 = (Sigma_xx - Sigma_yy) / (2p) versus packing fraction, mu = 0 in the
// paper (a study's [figures] fig07 entry; every friction's sweep without
// one). The paper: N1 > 0 at all densities (amorphous, no crystallisation) and
// decaying, quickly after nu = 0.75.
#include "figkit/sweep_figure.hpp"

int main(int argc, char** argv) {
  return cdrheo::app::run_main("fig07_firstnormalstress", argc, argv, [](cdrheo::app::Cli& cli) {
    return cdrheo::app::run_sweep_figure(cli, {"fig07_firstnormalstress", CDRHEO_FIGURE_DIR, {"N1"}, nullptr});
  });
}
