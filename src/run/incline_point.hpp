#pragma once
// One incline run, from deposition to steady profiles: the unit of work the
// incline drivers (figures 2 and 8) are built from. Deterministic in its
// inputs (the seed fixes the base and the insertion; the run draws no
// random numbers after that).
//
// Protocol:
//  1. deposition: base, random insertion in a dilute column, settling under
//     gravity normal to the base until KE per grain < ke_rest <m> g <D>
//     (scene/incline.hpp);
//  2. tilt to theta, run until the flow is steady (PlateauDetector): the
//     means of the flow rate Q and of the kinetic energy over the last two
//     quarters of the time since the tilt, [t/2, 3t/4] and [3t/4, t], agree
//     within max(steady_tol x value, 2 combined standard errors) (twice
//     that for KE, which goes as the square of the flow rate) - windows
//     that grow with t, so a slow approach cannot pass for a plateau - and
//     the layer moves (KE per grain above ke_flow); a pile whose KE falls
//     below ke_rest has stopped; no plateau by t_max is a flow that keeps
//     accelerating (or decelerating, or a pile that creeps below ke_flow)
//     and is reported so; a flow whose growth does not slow down is called
//     accelerating before t_max: from t_max/4 on, when Q has risen between
//     the last two quarters by more than 4x the allowed change and by at
//     least 90% of its rise at t/2, at every row for 10% of t (an approach to a
//     plateau rises less at t than at t/2; a constant acceleration rises by
//     2/7 at any t);
//  3. averaging for t_avg: profiles in slabs (measure/profiles.hpp), summed
//     per block of block_time for error bars; the layer's x momentum may
//     change by at most accel_tol of the impulse gravity gave it along the
//     slope over the window (else: drifting, not steady). That fraction is
//     what the x momentum balance misses (sigma = g sin(theta) M holds only
//     as far as the layer above does not accelerate). It is blind to a slow
//     dense flow that speeds up (its momentum is tiny next to the driving),
//     so the means of Q and KE over the two halves of the window must also
//     agree, within a looser margin than the plateau test's
//     (PlateauDetector::kDriftTolFactor, kDriftSeFactor): the slow
//     flow-rate fluctuations of a narrow strip make the plateau test's own
//     margin fail at random there.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/material.hpp"
#include "io/h5file.hpp"
#include "measure/block_average.hpp"
#include "measure/profiles.hpp"
#include "run/flow_verdict.hpp"
#include "scene/incline.hpp"

namespace cdrheo::app {

struct InclinePoint {
  PileOptions pile;             // Lx_D, H_D, ...
  InclineParams incline;        // theta_deg, dt, mu, tol, max_sweeps, relax, skin
  Material material;
  std::uint64_t seed = 1;
  double settle_dt = 8e-3;      // time step of the deposition
  double t_max = 2000;          // give up on a plateau after this time since the tilt
  double t_min = 20;            // no plateau verdict before this time since the tilt
  double steady_tol = 0.05;     // relative agreement of the quarter-window means
  double accel_tol = 0.03;      // largest fraction of the driving spent on acceleration
  double ke_flow = 1e-2;        // a plateau counts as flow only above this KE per grain, <m> g <D>
  double t_avg = 200;           // averaging time after the plateau
  double block_time = 2;        // time per profile block (block averaging)
  double series_dt = 0.5;       // time between series rows
  int sample_every = 1;         // steps between profile samples (impulses are
                                // spiky: every step, or the stress is noisy)
  double slab_D = 1.0;          // slab height, mean diameters
  double bulk_margin_D = 10.0;  // bulk: this far from the base and the surface
};

// Throws cdrheo::Error naming the first bad input.
void check_incline_point(const InclinePoint& pt);

struct InclineSeries {
  std::vector<double> t;            // time since the tilt
  std::vector<double> flow_rate;    // Q = sum pi r^2 v_x / Lx
  std::vector<double> ke;           // KE per mobile grain / (<m> g <D>)
  std::vector<double> sweeps_mean, sweeps_max, capped, max_overlap, contacts, rebuild_every;
  std::vector<double> averaging;    // 1 in the averaging window
};

struct ProfileTable {
  measure::Profiles value;                       // from the summed blocks
  std::map<std::string, std::vector<double>> err;  // block-averaging SE per slab, by column name
  std::map<std::string, std::vector<double>> col;  // derived columns (ratios, weights), by name
};

struct InclineResult {
  InclinePoint point;
  PileInfo pile;
  FlowStatus status = FlowStatus::steady;
  std::string message;               // one line: what happened
  double t_steady = 0;               // time since the tilt when the plateau was found
  PlateauDetector::Verdict plateau;  // at detection (or at the end)
  PlateauDetector::Verdict drift;    // halves of the averaging window
  double accel_fraction = 0;         // dP_x / (g sin(theta) M_total t_avg) over the averaging window
  InclineSeries series;
  ProfileTable profiles;
  double y_surface = 0;              // free surface: nu falls to half its bulk value
  double bulk_lo = 0, bulk_hi = 0;   // bulk slab centres in [bulk_lo, bulk_hi]
  std::vector<int> bulk_slabs;
  std::map<std::string, measure::MeanError> bulk;  // bulk means of the invariants
  // The same bulk averages block by block (the series their errors come
  // from, kept so that another error estimate can be taken from them).
  std::map<std::string, std::vector<double>> bulk_blocks;
  double T_slope = 0, T_intercept = 0, T_fit_rms = 0;  // linear fit of T(y) in the bulk
  std::int64_t steps = 0;            // after the tilt
  std::size_t blocks = 0;
  double capped_fraction = 0;
  double max_overlap_over_D = 0;     // largest overlap after the tilt / <D>
  double max_step_over_skin = 0;     // largest dt |v| / skin after the tilt
  double max_shear_step = 0;         // dt * max gd(y) of the profile (the shear code's dt*gd)
  double rebuild_every = 0;          // mean steps between Verlet rebuilds
  double sweeps_mean = 0;
  double wall_seconds = 0, deposition_seconds = 0;  // of the computation (not stored: files are deterministic)
  bool from_cache = false;           // read back from a point file (store/incline_record.hpp)
  Grains snapshot;                   // final configuration
  double snapshot_time = 0;
};

// A configuration to tilt instead of a fresh deposition: the final grains of
// another run on the same pile (a steady flow at a nearby angle, say), with
// that run's pile description. The run draws no random numbers, so the
// result is fixed by the start and the point's numerics.
struct InclineStart {
  Grains grains;   // mobile and fixed (inv_m = 0) grains, velocities included
  PileInfo pile;   // of the deposition the grains came from
};

// Throws cdrheo::Error unless `start` is a pile of this point (the same
// strip width and grain count); run_incline_point checks it too.
void check_incline_start(const InclinePoint& pt, const InclineStart& start);

// Runs the point: from its own deposition, or tilting `start` to the
// point's angle. A flow that is not steady comes back with that status and
// no bulk values (profiles of the averaging window are not computed);
// require_steady() turns it into an Error for drivers.
InclineResult run_incline_point(const InclinePoint& pt, const std::string& label, bool quiet,
                                const InclineStart* start = nullptr);
void require_steady(const InclineResult& r);

std::string summarize(const InclineResult& r);

}  // namespace cdrheo::app
