#pragma once
// The fluctuating speed |v~ - <v~>| / sqrt(T) of the grains of a shear
// point's snapshots (figure 1's colour), T the translational granular
// temperature <v~^2> - <v~>^2, so the ratio has mean square exactly 1: per
// grain in one snapshot, its mean there with the sampling error, and the
// mean in every snapshot of the point.
#include <vector>

#include "core/grains.hpp"
#include "run/shear_point.hpp"

namespace cdrheo::app {

// Per grain; T is set to the temperature. Throws cdrheo::Error if T = 0.
std::vector<double> speed_over_sqrtT(const Grains& g, double& T);

struct SnapshotSpeeds {
  double T = 0;                 // of the chosen snapshot
  std::vector<double> speed;    // its grains' speed ratios
  double mean = 0, sd = 0;      // over its grains (measure::mean, measure::sd)
  // Sampling error of the self-normalised mean <s> = <|v|> / sqrt(<|v|^2>)
  // for independent grains (delta method, <s^2> = 1): the SD of
  // q = s - <s> s^2 / 2 over sqrt(N). Smaller than sd(s)/sqrt(N) because a
  // snapshot with fast grains also has a large T.
  double se_grains = 0;
  std::vector<double> snap_strain, snap_means;  // every snapshot of the point: strain, mean speed ratio
  double sd_snap = 0;                           // SD of those means
};
SnapshotSpeeds snapshot_speeds(const ShearPointResult& r, const Snapshot& chosen);

}  // namespace cdrheo::app
