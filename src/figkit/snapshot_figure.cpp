#include "figkit/snapshot_figure.hpp"

#include <chrono>
#include <cstdio>

#include "run/relaxation_window.hpp"
#include "study/density_sweeps.hpp"

namespace cdrheo::app {

int run_snapshot_figure(Cli& cli, const SnapshotFigureSpec& spec,
                        const std::function<void(const SnapshotFigure&)>& draw) {
  auto& common = cli.common();
  SweepSettings s;
  add_sweep_options(cli, s);
  cli.remove("--replicas");  // the figure draws one run's configurations
  double nu = 0.80;
  cli.add_range("--nu", nu, 0.0, 0.9, spec.nu_help, "dimensionless", true, true);
  spec.add_options(cli);
  cli.parse();
  s.base.seed = common.seed;
  const auto t0 = std::chrono::steady_clock::now();
  const ShearPoint pt = sweep_point_at(s, nu);

  char inputs[400];
  std::snprintf(inputs, sizeof inputs, "N=%zu nu=%g mu=%g %s dstrain=%g tol=%g", pt.n, pt.nu, pt.shear.mu,
                window_text(pt).c_str(), pt.shear.dstrain, pt.shear.tol);
  FigureOutput out(cli, spec.name, inputs + spec.inputs(), spec.figure_dir);
  const SnapshotPoint sp = load_snapshot_point(pt, s.cache_dir, spec.name, common.quiet);
  draw({common, pt, sp, out});
  return out.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

}  // namespace cdrheo::app
