#pragma once
// The keys of a study file, once: section, name, what it sets and what it
// may hold. The reader (study/study_file.cpp) walks this list to read,
// check and report; a key not in it is an error.
#include <cstddef>
#include <string>

#include "study/study.hpp"

namespace cdrheo::app {

// What a key may hold: a real in [lo, hi] (ends open or closed), a whole
// number >= lo, or a string.
struct KeyRange {
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false;
};

inline constexpr double kUnbounded = 1e300;
inline constexpr KeyRange kPositive{0, kUnbounded, true, false}, kNonneg{0, kUnbounded, false, false};
inline constexpr KeyRange kUnitOpen{0, 1, true, true}, kRelax{0, 2, true, true}, kPacking{0, 0.9, true, true};
inline constexpr KeyRange kAngle{0, 90, true, true};

// The keys of everything but the incline: material, shear numerics, the
// single shear runs and the two kinds of shear sweep.
template <class Bind>
void shear_study_keys(Bind& b, Study& s) {
  const KeyRange &positive = kPositive, &nonneg = kNonneg, &relax = kRelax, &packing = kPacking;
  b.text("", "name", s.name, "the study's name (provenance, golden headers)");
  b.count("", "seed", s.seed, 0, "random seed of every point (packings, piles)");

  b.real("material", "mean_radius", s.material.mean_radius, positive, "mean grain radius <R> (length unit)");
  b.real("material", "relative_width", s.material.relative_width, KeyRange{0, 2, false, true},
         "full width of the flat radius distribution / <R>");

  b.real("shear", "dstrain", s.shear.dstrain, positive, "time step as a strain increment dt * gamma_dot");
  b.real("shear", "tol", s.shear.tol, positive, "NLGS relative tolerance");
  b.real("shear", "relax", s.shear.relax, relax, "NLGS over-relaxation");
  b.count("shear", "anderson", s.shear.anderson, 0, "Anderson mixing depth of the NLGS impulses (0: off)");
  b.count("shear", "anderson_period", s.shear.anderson_period, 1, "NLGS sweeps between Anderson mixes");
  b.count("shear", "max_sweeps", s.shear.max_sweeps, 1, "NLGS sweep cap per step");
  b.real("shear", "skin", s.shear.skin, positive, "Verlet skin (length)");

  b.count("single_shear", "N", s.single.n, 2, "grains of the single runs (figures 4, 5, 11)");
  b.real("single_shear", "nu", s.single.nu, packing, "packing fraction of the single runs");
  b.real("single_shear", "mu", s.single.mu, nonneg, "friction coefficient of the single runs");
  b.real("single_shear", "strain", s.single.strain, positive, "total strain");
  b.real("single_shear", "avg_from", s.single.avg_from, nonneg, "start of the steady window (strain)");

  b.count("density_sweep", "N", s.density.n, 2, "grains per point of the density sweeps");
  b.real("density_sweep", "strain", s.density.strain, positive, "total strain per point");
  b.real("density_sweep", "avg_from", s.density.avg_from, nonneg, "start of the steady window (strain)");
  b.real("density_sweep", "transient_relaxations", s.density.transient_relaxations, nonneg,
         "the window starts no earlier than this many energy relaxation strains (0: at avg_from)");
  b.real("density_sweep", "window_relaxations", s.density.window_relaxations, nonneg,
         "and holds at least this many, the run going on as needed (0: [avg_from, strain])");
  b.real("density_sweep", "max_strain", s.density.max_strain, nonneg,
         "no run goes past this strain (needed by the two keys above)");
  b.count("density_sweep", "sample_every", s.density.sample_every, 1, "steps per series row");
  b.count("density_sweep", "snapshots", s.density.snapshots, 0, "configurations kept per point");
  b.count("density_sweep", "replicas", s.density.replicas, 1, "independent runs of every point, seeds seed, seed + 1, ...");

  b.count("pressure_sweep", "N", s.pressure.n, 2, "grains per point of the pressure-controlled sweeps");
  b.real("pressure_sweep", "strain", s.pressure.strain, positive, "total strain per point");
  b.real("pressure_sweep", "avg_from", s.pressure.avg_from, nonneg, "start of the steady window (strain)");
  b.real("pressure_sweep", "dstrain_per_I", s.pressure.dstrain_per_I, positive,
         "time step dt * gamma_dot = min(shear.dstrain, dstrain_per_I * I)");
  b.count("pressure_sweep", "sample_every", s.pressure.sample_every, 1,
          "steps per series row at shear.dstrain (more at smaller steps: rows evenly spaced in strain)");
  b.real("pressure_sweep", "pressure_strain", s.pressure.pressure_strain, positive,
         "the feedback's strain constant at large I: a point at I uses max(pressure_strain, pressure_strain_I / I)");
  b.real("pressure_sweep", "pressure_strain_I", s.pressure.pressure_strain_I, nonneg,
         "the feedback's strain constant times I near jamming, where it grows like 1 / I");
  b.real("pressure_sweep", "filter_strain", s.pressure.filter_strain, positive,
         "strain over which the feedback averages the pressure");
  b.real("pressure_sweep", "filter_below_I", s.pressure.filter_below_I, nonneg,
         "below this I the filter strain shrinks in proportion to I: filter_strain * min(1, I / filter_below_I) "
         "(0: filter_strain at every I)");
  b.real("pressure_sweep", "hold_strain", s.pressure.hold_strain, nonneg,
         "the volume is held this long at the start, while the flow develops (strain)");
  b.real("pressure_sweep", "continue_below_I", s.pressure.continue_below_I, nonneg,
         "a point below this I starts from the final state of the point before it in its friction's list "
         "(0: every point from a packing at its start density)");
  b.count("pressure_sweep", "replicas", s.pressure.replicas, 1, "independent runs of every point, seeds seed, seed + 1, ...");
}

// The incline run and the angle sweeps.
template <class Bind>
void incline_study_keys(Bind& b, Study& s) {
  const KeyRange &positive = kPositive, &nonneg = kNonneg, &unit_open = kUnitOpen, &relax = kRelax;
  const KeyRange &packing = kPacking, &angle = kAngle;
  InclinePoint& q = s.incline;
  b.real("incline", "theta", q.incline.theta_deg, angle, "angle of the point of figures 2 and 8 (degrees)");
  b.real("incline", "mu", q.incline.mu, nonneg, "friction coefficient of the point of figures 2 and 8");
  b.real("incline", "g", q.incline.g, positive, "gravity |g| (length / time^2)");
  b.real("incline", "H", q.pile.H_D, positive, "pile height (mean diameters)");
  b.real("incline", "Lx", q.pile.Lx_D, positive, "strip width (mean diameters)");
  b.real("incline", "fill", q.pile.nu_fill, packing, "packing fraction that turns H into a grain count");
  b.real("incline", "insert_fraction", q.pile.insert_fraction, KeyRange{0, 0.5, true, true},
         "packing fraction of the random insertion column");
  b.real("incline", "ke_rest", q.pile.ke_rest, positive, "at rest: KE per grain below this (<m> g <D>)");
  b.real("incline", "max_settle_time", q.pile.max_settle_time, nonneg, "deposition time limit (0: automatic)");
  b.real("incline", "settle_dt", q.settle_dt, positive, "time step of the deposition");
  b.real("incline", "settle_tol", q.pile.settle_tol, positive, "NLGS tolerance of the deposition");
  b.real("incline", "dt", q.incline.dt, positive, "time step of the flow (sqrt(length/g))");
  b.real("incline", "tol", q.incline.tol, positive, "NLGS relative tolerance");
  b.real("incline", "relax", q.incline.relax, relax, "NLGS over-relaxation");
  b.count("incline", "anderson", q.incline.anderson, 0, "Anderson mixing depth of the NLGS impulses (0: off)");
  b.count("incline", "anderson_period", q.incline.anderson_period, 1, "NLGS sweeps between Anderson mixes");
  b.count("incline", "max_sweeps", q.incline.max_sweeps, 1, "NLGS sweep cap per step");
  b.real("incline", "skin", q.incline.skin, positive, "Verlet skin (length)");
  b.real("incline", "t_max", q.t_max, positive, "give up on a steady flow this long after the tilt");
  b.real("incline", "t_min", q.t_min, nonneg, "no verdict before this time after the tilt");
  b.real("incline", "t_avg", q.t_avg, positive, "averaging time once steady");
  b.real("incline", "block_time", q.block_time, positive, "profile block length for error bars");
  b.real("incline", "steady_tol", q.steady_tol, unit_open, "plateau: allowed relative change of Q");
  b.real("incline", "accel_tol", q.accel_tol, unit_open, "largest share of the driving spent accelerating");
  b.real("incline", "ke_flow", q.ke_flow, positive, "flowing: KE per grain above this (<m> g <D>)");
  b.real("incline", "series_dt", q.series_dt, positive, "time between series rows");
  b.count("incline", "sample_every", q.sample_every, 1, "steps between profile samples");
  b.real("incline", "slab", q.slab_D, positive, "slab height of the profiles (mean diameters)");
  b.real("incline", "bulk_margin", q.bulk_margin_D, nonneg, "bulk: this far from base and surface (mean diameters)");

  b.real("angle_sweep", "t_max", s.angle.t_max, positive, "t_max of the angle sweeps' points");
  b.real("angle_sweep", "t_avg", s.angle.t_avg, positive, "t_avg of the angle sweeps' points");
  b.count("angle_sweep", "replicas", s.angle.replicas, 1, "independent runs of every point, seeds seed, seed + 1, ...");
}

// bind.real(section, name, field, range, help), bind.count(...),
// bind.text(...) for every key; section "" is the top level.
template <class Bind>
void study_keys(Bind& b, Study& s) {
  shear_study_keys(b, s);
  incline_study_keys(b, s);
}

}  // namespace cdrheo::app
