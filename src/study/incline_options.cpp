#include "study/incline_options.hpp"

#include "study/presets.hpp"
#include "study/solver_options.hpp"

#include <cstdio>

namespace cdrheo::app {

void add_incline_options(Cli& cli, InclinePoint& pt) {
  cli.common();
  cli.remove("--threads");  // one incline run is serial: no thread count to honour
  cli.add_range("--theta", pt.incline.theta_deg, 0.0, 90.0, "incline angle", "degrees", false, true);
  cli.add_nonneg("--mu", pt.incline.mu, "Coulomb friction coefficient (grains and base)", "dimensionless");
  cli.add_positive("--H", pt.pile.H_D, "pile height (sets the number of grains at the fill packing fraction)",
                   "mean diameters <D> = 1.4");
  cli.add_positive("--Lx", pt.pile.Lx_D, "strip width, periodic in x", "mean diameters");
  cli.add_positive("--dt", pt.incline.dt, "time step of the flow", "sqrt(length/g); sqrt(<D>/g) = 1.183");
  cli.add_positive("--settle-dt", pt.settle_dt, "time step of the deposition", "sqrt(length/g)");
  cli.add_positive("--settle-tol", pt.pile.settle_tol, "NLGS tolerance of the deposition (its rest test needs a tight solve)",
                   "dimensionless");
  cli.add_positive("--tol", pt.incline.tol, "NLGS relative tolerance on the impulses", "dimensionless");
  cli.add_count("--max-sweeps", pt.incline.max_sweeps, 1, "NLGS sweep cap per step");
  cli.add_range("--relax", pt.incline.relax, 0.0, 2.0, "NLGS over-relaxation factor", "dimensionless", true, true);
  add_anderson_options(cli, pt.incline.anderson, pt.incline.anderson_period);
  cli.add_positive("--skin", pt.incline.skin, "Verlet skin", "length, <R> = 0.7");
  cli.add_positive("--t-max", pt.t_max, "give up on a steady flow this long after the tilt", "sqrt(length/g)");
  cli.add_nonneg("--t-min", pt.t_min, "no steady/stopped verdict before this time after the tilt", "sqrt(length/g)");
  cli.add_positive("--t-avg", pt.t_avg, "averaging time once steady", "sqrt(length/g)");
  cli.add_positive("--block-time", pt.block_time, "profile block length for error bars", "sqrt(length/g)");
  cli.add_range("--steady-tol", pt.steady_tol, 0.0, 1.0,
                "plateau: relative change allowed between the last two quarter windows of Q (2x for KE)",
                "dimensionless", true, true);
  cli.add_range("--accel-tol", pt.accel_tol, 0.0, 1.0,
                "steady: largest fraction of the driving impulse spent accelerating the layer", "dimensionless", true,
                true);
  cli.add_positive("--series-dt", pt.series_dt, "time between series rows (steady test)", "sqrt(length/g)");
  cli.add_count("--sample-every", pt.sample_every, 1, "steps between profile samples");
  cli.add_positive("--slab", pt.slab_D, "slab height of the profiles", "mean diameters");
  cli.add_nonneg("--bulk-margin", pt.bulk_margin_D, "bulk: this far from the base and from the surface",
                 "mean diameters");
  cli.add_range("--fill", pt.pile.nu_fill, 0.0, 0.9, "packing fraction that turns H into a grain count",
                "dimensionless", true, true);
  cli.add_positive("--ke-rest", pt.pile.ke_rest, "at rest: kinetic energy per grain below this", "<m> g <D>");
  cli.add_positive("--ke-flow", pt.ke_flow, "flowing: a plateau counts only above this kinetic energy per grain",
                   "<m> g <D>");
  on_study(cli, [&pt](const Study& s) { apply_incline_preset(s, pt); });
}

void finish_incline_options(const CommonOptions& common, InclinePoint& pt) {
  pt.seed = common.seed;
  check_incline_point(pt);
}

std::string describe_inputs(const InclinePoint& pt) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "theta=%g mu=%g H=%g Lx=%g dt=%g settle_dt=%g tol=%g relax=%g anderson=%d/%d skin=%g t_avg=%g t_max=%g "
                "steady_tol=%g accel_tol=%g slab=%g bulk_margin=%g",
                pt.incline.theta_deg, pt.incline.mu, pt.pile.H_D, pt.pile.Lx_D, pt.incline.dt, pt.settle_dt,
                pt.incline.tol, pt.incline.relax, pt.incline.anderson, pt.incline.anderson_period, pt.incline.skin, pt.t_avg, pt.t_max, pt.steady_tol, pt.accel_tol,
                pt.slab_D, pt.bulk_margin_D);
  return buf;
}

}  // namespace cdrheo::app
