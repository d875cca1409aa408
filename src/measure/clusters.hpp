#pragma once
// Sets of marked grains (e.g. those with a large D^2_min): their clusters on
// a neighbour graph, a random-placement null for the cluster sizes, and the
// overlap of two sets against the hypergeometric null (the overlap of two
// sets of the same sizes placed at random).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/grains.hpp"
#include "core/lees_edwards.hpp"

namespace cdrheo::measure {

// Undirected graph of grain pairs with gap |d| - r_i - r_j below gap_max
// (minimum image through the cell): contacts and near contacts.
struct NeighbourGraph {
  std::vector<std::vector<std::uint32_t>> adj;
  std::size_t size() const { return adj.size(); }
  std::size_t edges() const;
};
NeighbourGraph near_neighbours(const Grains& g, const LeesEdwardsCell& cell, double gap_max);

struct ClusterStats {
  std::vector<int> label;            // per grain: cluster index, -1 if unmarked
  std::vector<std::size_t> sizes;    // per cluster, largest first
  std::size_t members = 0;           // marked grains
  std::size_t largest = 0;
  double mean_size = 0;              // mean over clusters (members / clusters)
  double weighted_mean_size = 0;     // mean size of the cluster a marked grain belongs to: sum s^2 / sum s
  std::size_t singletons = 0;        // clusters of size 1
  // histogram[s] = number of clusters of size s (s = 0 .. largest)
  std::vector<std::size_t> histogram() const;
};
// Connected components of the marked grains through the graph's edges.
ClusterStats clusters(const NeighbourGraph& graph, const std::vector<char>& marked);

// Cluster sizes of `count` grains chosen uniformly at random (without
// replacement), averaged over `trials` draws from a seeded generator: what
// the same number of marked grains gives with no spatial correlation.
struct ClusterNull {
  double mean_size = 0, mean_size_sd = 0;            // over the trials
  double weighted_mean_size = 0, weighted_mean_size_sd = 0;
  double largest = 0, largest_sd = 0;
  int trials = 0;
};
ClusterNull random_cluster_null(const NeighbourGraph& graph, std::size_t count, int trials, std::uint64_t seed);

// |A n B| of two marked sets of the same N grains, against the
// hypergeometric null X ~ Hypergeometric(N, |A|, |B|) (|B| drawn at random
// among N of which |A| are marked):
//   expected = |A||B|/N, sd^2 = |A||B|(N-|A|)(N-|B|) / (N^2 (N-1)),
//   ratio = |A n B| / expected, z = (|A n B| - expected) / sd,
//   p_upper = P(X >= |A n B|), p_lower = P(X <= |A n B|) (GSL).
struct SetOverlap {
  std::size_t n = 0, a = 0, b = 0, both = 0;
  double expected = 0, ratio = 0, sd = 0, z = 0, p_upper = 1, p_lower = 1;
  double jaccard = 0;  // |A n B| / |A u B|
};
SetOverlap set_overlap(const std::vector<char>& a, const std::vector<char>& b);

}  // namespace cdrheo::measure
