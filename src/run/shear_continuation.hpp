#pragma once
// Runs continued from a given configuration (a cached snapshot, say) with a
// point's shear parameters (step, tolerance, skin), keeping the
// configurations reached at chosen strains: what figure 12 measures the
// non-affine motion on. The engine shears only with gamma_dot > 0, so a
// reversed run is a forward run of the mirror image x -> -x
// (measure::mirror_x: x -> -x, v~_x -> -v~_x, w~ -> -w~, offset -> -offset),
// mirrored back into the original frame.
#include <cstdint>
#include <vector>

#include "run/shear_point.hpp"

namespace cdrheo::app {

struct ShearContinuation {
  Snapshot start;              // as given, strain 0
  std::vector<Snapshot> at;    // at each asked strain (grains by id), original frame; strain < 0 if reversed
  // Reversed runs only: the start and the configurations as the engine ran them (mirrored frame).
  Snapshot engine_start;
  std::vector<Snapshot> engine_at;
  std::int64_t steps = 0;          // steps run
  std::int64_t capped = 0;         // steps whose solve stopped at the sweep cap
  double max_overlap_over_D = 0;   // largest overlap over the run / <D>
  double wall_seconds = 0;
};

// Shears `start` on to each of `strains` (increasing, each a whole number of
// steps of p.dstrain to 1e-9, else cdrheo::Error), backwards if `reversed`.
ShearContinuation continue_shear(const Snapshot& start, const ShearParams& p, const std::vector<double>& strains,
                                 double mean_diameter, bool reversed = false);

// A forward and a reversed continuation from the same start.
struct ShearBothWays {
  ShearContinuation forward, reversed;
  std::int64_t steps() const { return forward.steps + reversed.steps; }
  std::int64_t capped() const { return forward.capped + reversed.capped; }
  double max_overlap_over_D() const;
  double wall_seconds() const { return forward.wall_seconds + reversed.wall_seconds; }
};
ShearBothWays continue_both_ways(const Snapshot& start, const ShearParams& p, const std::vector<double>& forward,
                                 const std::vector<double>& reversed, double mean_diameter);

// The configuration with every grain on the affine flow: peculiar velocities
// and spins set to zero, positions and offset kept.
Snapshot on_affine_flow(Snapshot s);

// The start of the same trajectory at gamma_dot * factor (hard disks have no
// time scale but 1/gamma_dot): peculiar velocities and spins times factor.
Snapshot with_rate_scaled(Snapshot s, double factor);

}  // namespace cdrheo::app
