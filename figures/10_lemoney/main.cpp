// Figure 10 (lemoney): sigma/p versus gd/sqrt(T) in steady flow, simple
// shear (circles) and the bulk of incline flows (squares, steady angles
// only), frictionless (open) and mu = 0.4 (filled). The paper: both
// geometries fall on one curve per friction, that of a yield-stress fluid
// (linear at large gd/sqrt(T), a yield value of sigma/p as gd/sqrt(T) -> 0).
#include <chrono>

#include "app/cli.hpp"
#include "app/cross_geometry.hpp"
#include "app/figure_output.hpp"

using namespace cdrheo;

int main(int argc, char** argv) {
  return app::run_main("fig10_lemoney", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    app::CrossGeometrySettings s;
    s.frictional = true;
    app::add_cross_geometry_options(cli, s);
    cli.parse();
    app::finish_cross_geometry_options(common, s);
    const auto t0 = std::chrono::steady_clock::now();
    app::FigureOutput out(cli, "fig10_lemoney", app::describe_inputs(s), CDRHEO_FIGURE_DIR);

    const app::CrossGeometryRuns r = app::run_cross_geometry(s);
    io::H5Writer h5(out.file("fig10_lemoney.h5"));
    io::write_provenance(h5, out.provenance());
    app::write_cross_geometry(out, h5, s, r);
    h5.commit();

    app::golden_incline_sweep(out, r.incline_mu0, "mu0", {"sigma_over_p", "gd_over_sqrtT"});
    app::golden_incline_sweep(out, r.incline_muf, "mu0.4", {"nu", "sigma_over_p", "gd_over_sqrtT", "T_over_p"});
    return out.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
}
