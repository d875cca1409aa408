#pragma once
// Non-affine motion between configurations (paper Section V.B.2, figure
// 12): the D^2_min map of every grain (measure/d2min.hpp) over several
// strain intervals, the grains above one reference value ("black") with
// their clusters against random placement, and how the black sets of the
// maps overlap against chance (measure/clusters.hpp).
//
// The reference value is pooled over some of the maps: midway between the
// K-th and (K+1)-th largest of their pooled values, K = round(fraction x
// pooled count), so exactly K pooled values lie above it; each map is then
// cut at that same value. Clusters: black grains linked when their gap in
// the map's earlier configuration is below link_gap <D>.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "measure/clusters.hpp"
#include "measure/d2min.hpp"
#include "run/shear_continuation.hpp"

namespace cdrheo::app {

struct NonaffineSettings {
  double cutoff = 2.8;          // D^2 neighbours: centre distance below this (length; paper: 2 <D>)
  double black_fraction = 0.1;  // of the pooled values above the reference value
  double link_gap = 0.2;        // <D>: black grains with a smaller gap are one cluster
  int null_trials = 200;        // random placements for the cluster-size null
  bool per_neighbour = false;   // threshold D^2 / neighbours instead of D^2
  double mean_diameter = 1.4;
};

// The reference value exceeded by exactly round(fraction x count) of the
// values of `maps` pooled (see above). Throws cdrheo::Error when that count
// is 0 or all of them.
double pooled_threshold(const std::vector<const std::vector<double>*>& maps, double fraction);

// Marks the values above the threshold of `v` alone at `fraction`.
std::vector<char> top_fraction(const std::vector<double>& v, double fraction);

// D^2 of the grains from `earlier` to `later` (matched by id).
struct NonaffineInterval {
  std::string name;  // for messages
  const Snapshot* earlier = nullptr;
  const Snapshot* later = nullptr;
};

struct NonaffineMap {
  const Snapshot* earlier = nullptr;  // the interval's earlier configuration (not owned)
  measure::D2minResult d2;
  std::vector<char> black;            // value above the reference value
  measure::NeighbourGraph graph;      // gaps below link_gap <D> in the earlier configuration
  measure::ClusterStats clusters;     // of the black grains on the graph
  measure::ClusterNull null;          // as many grains placed at random on the graph
  double fraction = 0;                // black grains / N
  // D^2 or D^2 / neighbours: the values thresholded.
  const std::vector<double>& values(bool per_neighbour) const {
    return per_neighbour ? d2.d2_per_neighbour : d2.d2;
  }
};

struct NonaffineComparison {
  std::vector<NonaffineMap> maps;  // one per interval, in their order
  double d2_ref = 0;               // the pooled reference value
  bool per_neighbour = false;      // the values thresholded are D^2 / neighbours (else D^2)
  // [i][j] over every pair of maps: overlap of the black sets; the same with
  // each map cut at its own top black_fraction (equal sizes, so it compares
  // locations only); Spearman's correlation of the values.
  std::vector<std::vector<measure::SetOverlap>> overlap, own_quantile;
  std::vector<std::vector<double>> spearman;
};

// The maps of `intervals`, the reference value pooled over the maps of
// index `pooled`; the cluster null of map k is seeded with seed + k. Throws
// cdrheo::Error if a grain has no affine fit (fewer than 2 neighbours
// within the cutoff).
NonaffineComparison compare_nonaffine_maps(const std::vector<NonaffineInterval>& intervals,
                                           const std::vector<std::size_t>& pooled, const NonaffineSettings& s,
                                           std::uint64_t seed);

// How the overlaps depend on the pooled fraction: the comparison at each of
// `fractions`, and at the chosen one with the other normalisation (D^2
// against D^2 / neighbours), with per map the grains black in both
// normalisations. Cheap cluster nulls (2 trials, seed 1): only fractions
// and overlaps are meant to be read from them.
struct NonaffineSensitivity {
  std::vector<double> fractions;
  std::vector<NonaffineComparison> at_fraction;
  NonaffineComparison other_normalisation;
  std::vector<std::size_t> common_black;
};
NonaffineSensitivity nonaffine_sensitivity(const std::vector<NonaffineInterval>& intervals,
                                           const std::vector<std::size_t>& pooled, const NonaffineSettings& s,
                                           const std::vector<double>& fractions, const NonaffineComparison& chosen);

// The non-affinity that a configuration's own velocities produce over dt
// alone: D^2 of r -> r + v~ dt (no contacts; the affine flow drops out of
// D^2), its top black_fraction set against the black sets of the maps of
// index `maps`, and the Spearman correlation of the values.
struct BallisticComparison {
  std::vector<measure::SetOverlap> overlap;  // one per compared map
  std::vector<double> spearman;
};
BallisticComparison compare_ballistic(const Snapshot& start, double dt, const NonaffineSettings& s,
                                      const NonaffineComparison& c, const std::vector<std::size_t>& maps);

// Per map, how a comparison differs from a reference one of the same grains:
// grains black in one only, and the largest relative change of D^2.
struct MapDifference {
  std::size_t flips = 0;
  double max_rel_d2 = 0;
};
std::vector<MapDifference> map_differences(const NonaffineComparison& c, const NonaffineComparison& reference);

// The closest any thresholded value lies to the reference value, relative:
// min |value / d2_ref - 1| over every map and grain.
double threshold_margin(const NonaffineComparison& c);

// Self-check of the mirror trick: D^2 of the reversed run's first interval
// computed in the engine's (mirrored) frame must equal `map` (the same
// interval in the original frame) grain by grain, to 1e-8 relative; throws
// cdrheo::Error otherwise.
void check_mirror_frame(const ShearContinuation& reversed, const NonaffineMap& map, double cutoff);

}  // namespace cdrheo::app
