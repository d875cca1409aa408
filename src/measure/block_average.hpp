#pragma once
// Error bars for the mean of a time-correlated steady-state series
// (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461 (1989)).
#include <cstddef>
#include <vector>

namespace cdrheo::measure {

struct MeanError {
  double mean;             // mean of all n samples
  double error;            // standard error of the mean, correlations included
  std::size_t n;           // number of samples
  std::size_t block_size;  // samples per block (the chosen blocking level, or a batch)
};

// Blocking analysis: repeatedly pair-average the series and take the standard
// error at the first level (with >= 8 blocks) where it stops rising beyond its
// own uncertainty; with no such plateau, the largest estimate (conservative).
// n < 2: error = NaN (n == 0 also gives mean = NaN). 2 <= n < 8 (no level with
// 8 blocks): the naive uncorrelated estimate, block_size 1 - an underestimate
// if the samples are correlated.
MeanError block_average(const std::vector<double>& x);

// values[i] for every i with lo <= key[i] <= hi, in order (e.g. the samples in
// the steady strain window). Throws cdrheo::Error on size mismatch or lo > hi.
std::vector<double> slice_by(const std::vector<double>& key, const std::vector<double>& values,
                             double lo, double hi);

}  // namespace cdrheo::measure
