#pragma once
// The pressure-controlled sweeps (beyond the paper; figures 15-17): per
// friction coefficient, simple shear at a prescribed inertial number I,
// the cell dilating to hold the pressure rho_s (gd <D> / I)^2
// (scene/simple_shear.hpp, docs/pressure_shear.md). Each run starts from a
// packing at its own start density (the study's start_densities: near the
// steady one, so that the feedback's transient is over well before the
// window), or below continue_below_I from the final state of the point
// before it, and is a cached point like any other, run as R replicas.
#include <algorithm>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "run/shear_point.hpp"
#include "store/point_cache.hpp"
#include "study/density_sweeps.hpp"
#include "study/study.hpp"

namespace cdrheo::app {

struct InertialPoints {
  double mu = 0;
  std::vector<double> inertial_numbers, start_densities;  // one start per point from a packing (StudyFriction)
};

struct PressureSweepSettings {
  ShearPoint base;  // N, strain, window, numerics, feedback; start nu, pressure, dstrain set per point
  double dstrain_per_I = 1e-2;  // dt * gd = min(base.shear.dstrain, dstrain_per_I * I)
  double pressure_strain_I = 0.2;  // the feedback's strain constant at I: max(base.shear.pressure_strain, this / I)
  double filter_below_I = 0;       // the filter strain at I: filter_strain_at
  double continue_below_I = 0;     // points below it continue the point before (study/study.hpp continues_previous)
  std::vector<InertialPoints> frictions;  // the study's order
  int replicas = 1;
  std::string cache_dir = kDefaultCacheDir;
};

// The study's [pressure_sweep] and the inertial numbers of every [[friction]]
// entry that `figure` draws.
void apply_pressure_sweep_preset(const Study& s, PressureSweepSettings& sw, const std::string& figure);

// --N --strain --avg-from --replicas --cache, study-aware.
void add_pressure_sweep_options(Cli& cli, PressureSweepSettings& s);

// The point at inertial number I of friction mu, starting at start_nu. Its
// step is min(dstrain, dstrain_per_I I): the collisions of a slow, dense
// flow are resolved at the same overlap per step as a fast one's; its series
// rows stay evenly spaced in strain (sample_every scaled by the step). Its
// feedback's strain constant is max(pressure_strain, pressure_strain_I / I): the
// first keeps the feedback slow against its filter at large I (a fast one
// is a heat sink), the second keeps the loop damped near jamming, where
// dln p / dln nu grows like 1/I (scene/simple_shear.hpp).
ShearPoint pressure_point(const PressureSweepSettings& s, double mu, double I, double start_nu);

// That strain constant: max(pressure_strain, pressure_strain_I / I).
inline double feedback_strain_at(double pressure_strain, double pressure_strain_I, double I) {
  return std::max(pressure_strain, pressure_strain_I / I);
}

// The feedback's filter strain at I: filter_strain * min(1, I / filter_below_I),
// filter_strain at every I for filter_below_I = 0. Near jamming the loop's
// overshoot grows with the filter's lag times dln p / dln nu, which grows
// like 1 / I (docs/pressure_shear.md).
inline double filter_strain_at(double filter_strain, double filter_below_I, double I) {
  return filter_below_I > 0 ? filter_strain * std::min(1.0, I / filter_below_I) : filter_strain;
}

// The points of friction mu, in the study's order (none if it has no such
// friction). A point below continue_below_I continues the one before it
// (ShearPoint::start_from), which then keeps its final configuration.
std::vector<ShearPoint> pressure_sweep(const PressureSweepSettings& s, double mu);

// Every friction's sweep, run as one list (study/density_sweeps.hpp).
DensitySweeps run_pressure_sweeps(const PressureSweepSettings& s, const SweepOptions& opt);

// "I=0.5-0.02 (5+5 points)": the sweeps, for input summaries.
std::string pressure_sweep_text(const PressureSweepSettings& s);

// Both kinds of simple-shear sweep (figures 16, 17): the density sweep with
// its options (--N, --strain, ... set its points), the pressure-controlled
// sweep as the study gives it, one --replicas for both when given, one cache.
struct BothShearSweeps {
  SweepSettings fixed;
  PressureSweepSettings controlled;
  bool replicas_given = false;
};
void add_both_shear_sweep_options(Cli& cli, BothShearSweeps& s);
// After cli.parse(): the seed, the shared cache and --replicas.
void finish_both_shear_sweep_options(const CommonOptions& common, BothShearSweeps& s);

// Their outcomes, and every friction either has, in the study's order.
struct BothShearOutcomes {
  DensitySweeps fixed, controlled;
  std::vector<double> mus;
};
BothShearOutcomes run_both_shear_sweeps(const BothShearSweeps& s, const SweepOptions& opt);

// "fixed volume: N=400 points=10+7 replicas=3; controlled: N=400 I=... replicas=3".
std::string both_shear_sweeps_text(const BothShearSweeps& s);

}  // namespace cdrheo::app
