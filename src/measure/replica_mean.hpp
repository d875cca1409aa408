#pragma once
// The value of a state point run as R independent replicas (the same inputs,
// other seeds), each replica a steady mean with its within-run error.
//
// The replicas are exchangeable (same numerics, same window), so the value is
// their plain mean: weighting by the within-run errors would pull it toward
// the replicas whose errors came out small, a bias for quantities whose error
// grows with their value (T, p).
//
// The error is a random-effects estimate with equal weights. The variance of
// one replica's mean is estimated twice: from the replicas' own errors (the
// mean of s_i^2) and from their scatter (the sample variance s_rep^2 of the R
// means, R - 1 degrees of freedom). Scatter beyond what the within-run
// errors allow is a between-run variance tau^2 = max(0, s_rep^2 - mean s_i^2)
// (method of moments, truncated at zero) added to them, so
//     error^2 = (mean s_i^2 + tau^2) / R = max(mean s_i^2, s_rep^2) / R.
// Within-run errors that are too small (long correlations the window cannot
// resolve) are thus replaced by the scatter; with R = 2 or 3 the scatter is
// itself uncertain by 40-70%, which is why it is not used alone.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "measure/block_average.hpp"

namespace cdrheo::measure {

struct ReplicaMean {
  MeanError value;       // mean over replicas and its error (above); n: samples of all replicas,
                         // block_size: the largest replica's
  int replicas = 0;
  double scatter_error;  // s_rep / sqrt(R) (NaN for R = 1)
  double within_error;   // sqrt(mean s_i^2 / R)
};

// What one replica of a combined point keeps: its seed, its steady values
// with their within-run errors, and in a word or a line what became of it
// (a flow status, or why its solves are not trusted; "" for a trusted shear run).
struct ReplicaValues {
  std::uint64_t seed = 0;
  std::map<std::string, MeanError> values;
  std::string verdict;
};

// R >= 1 runs; R = 1 returns that run's MeanError unchanged (bit for bit). A
// run whose error is NaN (too few samples) leaves the scatter alone to give
// the error. Throws cdrheo::Error for an empty list.
ReplicaMean combine_replicas(const std::vector<MeanError>& runs);

// combine_replicas of the entry `name` of every replica's values (each must hold it).
ReplicaMean combine_replicas(const std::vector<ReplicaValues>& replicas, const std::string& name);

}  // namespace cdrheo::measure
