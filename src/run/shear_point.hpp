#pragma once
// One simple-shear state point, from packing to steady averages: the unit of
// work every shear driver and sweep is built from. Deterministic in its
// inputs (the seed fixes the packing; the run itself has no randomness).
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "base/error.hpp"
#include "core/material.hpp"
#include "io/h5file.hpp"
#include "measure/block_average.hpp"
#include "run/shear_series.hpp"
#include "scene/simple_shear.hpp"

namespace cdrheo::app {

struct ShearPoint {
  std::size_t n = 400;
  double nu = 0.8;
  double strain = 4.0;      // total strain
  double avg_from = 1.0;    // steady window [avg_from, strain]
  int sample_every = 10;    // steps per series row
  std::uint64_t seed = 1;
  bool energy = true;       // keep the energy ledger
  int snapshots = 0;        // configurations kept, evenly spaced over the run's last stretch, the last at the end
  // The window in energy relaxation strains s_E (run/relaxation_window.hpp);
  // both 0: the fixed window [avg_from, strain]. Otherwise strain and
  // avg_from are the shortest run and earliest start, and the run goes on
  // (never past max_strain) until the window starts after
  // transient_relaxations s_E and holds window_relaxations s_E.
  double transient_relaxations = 0, window_relaxations = 0;
  double max_strain = 0;
  ShearParams shear;        // gamma_dot, dstrain, mu, tol, sweeps, skin
  Material material;
  // A continued run (pressure control only): it starts from the final
  // configuration (last snapshot) of this point's run instead of a packing
  // at nu, and that point's key is part of its own. The predecessor keeps
  // snapshots >= 1; the store runs or loads it first (store/shear_sweep.hpp).
  std::shared_ptr<const ShearPoint> start_from;
};

struct Snapshot {
  double strain = 0;
  LeesEdwardsCell cell;  // with the offset at that strain
  Grains grains;
};

struct ShearPointResult {
  ShearPoint point;
  ShearSeries series;
  std::vector<double> alpha;
  // Steady averages with batch-means errors, keyed by name
  // (p_over_gd2, sigma_over_gd2, T_over_gd2, sigma_over_p, gd_over_sqrtT,
  // T_over_p, N1, alpha, inertial_number, sweeps; and nu under pressure control).
  std::map<std::string, measure::MeanError> steady;
  double window_from = 0, window_to = 0;  // the steady window of those averages (strain)
  double relaxation_strain = 0;           // s_E over it (run/relaxation_window.hpp)
  bool window_short = false;              // max_strain came first: fewer s_E in it than asked
  double L = 0;
  std::int64_t steps = 0;
  double capped_fraction = 0;
  double max_overlap_over_D = 0;  // largest overlap of the whole run / <D>
  double mean_overlap_over_D = 0; // mean overlap of loaded contacts over the run / <D>
  double energy_closure = 0;      // (injected - dissipated - dKE) / injected, exact ledger
  double stress_closure = 0;      // (int sigma gd A dt - dissipated - dKE) / int sigma gd A dt (and the p dA work)
  std::int64_t feedback_clamped_steps = 0;  // pressure control: window steps off the feedback's linear part
  // Pressure control (0 at fixed volume): nu of the window's second half
  // minus its first, with the halves' errors combined (nu_drift_z below).
  measure::MeanError nu_drift{0, 0, 0, 0};
  double wall_seconds = 0, packing_seconds = 0;
  double cpu_seconds = 0;          // process CPU (all threads) of the run after the packing
  std::vector<Snapshot> snapshots;
};

// Pressure control (0 at fixed volume), from the record's own values, so a
// point of replicas gets its combination's: the drift of nu in its error,
// and the window's mean p / gd^2 minus the target's in the mean's error.
double nu_drift_z(const ShearPointResult& r);
double pressure_z(const ShearPointResult& r);

// Whether the solver kept up over the run (run/solver_trust.hpp) and the
// window held the relaxation strains asked for. Returns "" when trusted, else
// the reason. Untrusted points are drawn apart (or left out) and reported.
std::string distrust_reason(const ShearPointResult& r);

// Checkpointing of a run (none by default). With a checkpoint path, a run
// finding a checkpoint of the same point there resumes from it, writes one
// every checkpoint_seconds of wall time (between series rows), and removes it
// when complete; stop_after_strain ends the run early with Stopped after
// writing a checkpoint (runs in chunks, and the restart tests).
//
// start: begin from this configuration (positions, velocities, cell offset;
// no impulses, so every run from it starts alike) instead of a fresh packing;
// the strain axis then counts from it. A checkpoint goes with it only for
// a continued point (ShearPoint::start_from), whose key names that start.
struct RunControl {
  std::string checkpoint;
  double checkpoint_seconds = 300;
  double stop_after_strain = 1e300;
  const Snapshot* start = nullptr;
};

// Thrown when a run stops early on purpose (RunControl::stop_after_strain).
struct Stopped : Error {
  using Error::Error;
};

// Runs the point; progress on stderr unless quiet.
ShearPointResult run_shear_point(const ShearPoint& pt, const std::string& label, bool quiet,
                                 const RunControl& ctl = {});

// The packing fraction of every series row: the point's own at fixed
// volume (exactly, as asked), the measured one under pressure control; and
// its mean over the rows in the strain window [lo, hi].
std::vector<double> row_packing_fractions(const ShearPoint& pt, const ShearSeries& s);
double window_packing_fraction(const ShearPoint& pt, const ShearSeries& s, double lo, double hi);

// The invariants of every series row: p/gd^2, sigma/gd^2, T/gd^2, sigma/p,
// gd/sqrt(T) and T/p.
struct ShearInvariants {
  std::vector<double> p_gd2, s_gd2, T_gd2, s_p, gd_sqrtT, T_p;
};

// The inertial number of a steady state, I = gd <D> sqrt(rho_s / <p>), from
// the window's mean p/gd^2 (its error carried through), rho_s = 4/pi the
// grains' own areal mass density (the usual definition, which the mu(I)
// laws use). Not a mean of each row's I: that is a mean of a convex
// function of the row pressure, which depends on how much p fluctuates.
measure::MeanError inertial_number(const measure::MeanError& p_over_gd2, double mean_diameter);
// Its inverse: the pressure rho_s (gd <D> / I)^2 at which a run sheared at
// gamma_dot has inertial number I.
double pressure_at_inertial_number(double I, double gamma_dot, double mean_diameter);
// The inertial number a pressure-controlled point prescribes (from its target pressure).
double prescribed_inertial_number(const ShearPoint& pt);
ShearInvariants shear_invariants(const ShearPoint& pt, const ShearSeries& s);

// One-line summary for logs and notes.
std::string summarize(const ShearPointResult& r);

}  // namespace cdrheo::app
