#include "study/shear_options.hpp"

#include "study/presets.hpp"
#include "study/solver_options.hpp"

#include "base/error.hpp"

namespace cdrheo::app {

void add_shear_options(Cli& cli, ShearPoint& pt) {
  cli.add_count("--N", pt.n, std::size_t{2}, "number of grains");
  cli.add_range("--nu", pt.nu, 0.0, 0.9, "packing fraction", "dimensionless", true, true);
  cli.add_nonneg("--mu", pt.shear.mu, "Coulomb friction coefficient", "dimensionless");
  cli.add_positive("--gamma-dot", pt.shear.gamma_dot, "shear rate", "1/time");
  cli.add_positive("--dstrain", pt.shear.dstrain, "time step as a strain increment dt*gamma_dot", "strain");
  cli.add_positive("--tol", pt.shear.tol, "NLGS relative tolerance on the impulses", "dimensionless");
  cli.add_count("--max-sweeps", pt.shear.max_sweeps, 1, "NLGS sweep cap per step");
  cli.add_range("--relax", pt.shear.relax, 0.0, 2.0, "NLGS over-relaxation factor", "dimensionless", true, true);
  add_anderson_options(cli, pt.shear.anderson, pt.shear.anderson_period);
  cli.add_positive("--skin", pt.shear.skin, "Verlet skin", "length, <R> = 0.7");
  cli.add_positive("--strain", pt.strain, "total shear strain", "strain");
  cli.add_nonneg("--avg-from", pt.avg_from, "start of the steady-state window", "strain");
  cli.add_count("--sample-every", pt.sample_every, 1, "steps per time-series row");
  on_study(cli, [&pt](const Study& s) { apply_shear_preset(s, pt); });
}

void add_run_control_options(Cli& cli, RunControl& ctl) {
  cli.add_string("--checkpoint", ctl.checkpoint, "checkpoint file: resume from it if present, write it while running");
  cli.add_positive("--checkpoint-every", ctl.checkpoint_seconds, "wall time between checkpoints", "s");
  cli.add_positive("--stop-after", ctl.stop_after_strain, "write a checkpoint at this strain and stop (exit 3)", "strain");
}

void finish_shear_options(const CommonOptions& common, ShearPoint& pt) {
  pt.seed = common.seed;
  // Solver threads only when asked for: on this shared 2-core machine two
  // solver threads are 1.8x faster than one at mu = 0 but no faster at
  // mu = 0.4 (N = 2500, README Benchmarks), and sweeps already fill the cores
  // with points. Results do not depend on the count.
  pt.shear.threads = common.threads > 0 ? static_cast<unsigned>(common.threads) : 1u;
  if (pt.avg_from >= pt.strain)
    throw Error("--avg-from (" + std::to_string(pt.avg_from) + ") must be below --strain (" +
                std::to_string(pt.strain) + ")");
}

}  // namespace cdrheo::app
