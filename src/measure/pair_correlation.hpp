#pragma once
// Pair correlation g(d) of a polydisperse disk packing in the paper's reduced
// distance d = |r_ij| / (R_i + R_j), so d = 1 is contact for every pair
// (Lois, Lemaitre & Carlson 2005, Figure 3).
//
// Normalisation: g -> 1 for an ideal gas (uniform, uncorrelated centres) of
// the same radii in the same cell. For one configuration the ideal-gas
// expectation of the number of pairs i < j with d in [d_k, d_k + h) is
//   E_k = pi ((d_k + h)^2 - d_k^2) / A * S,   S = sum_{i<j} (R_i + R_j)^2
//       = (N - 2) sum R^2 + (sum R)^2,
// and g_k = sum over configurations of the pair counts / sum of E_k.
//
// Pairs are found with LeesEdwardsCell::separation (minimum image), which is
// unique only while |r_ij| < L/2: add() refuses a cell with
// d_max * 2 r_max >= L/2.
#include <cstddef>
#include <vector>

#include "core/grains.hpp"
#include "core/lees_edwards.hpp"

namespace cdrheo::measure {

class PairCorrelation {
 public:
  // Bins [k h, (k + 1) h), k = 0 .. d_max/h - 1; d_max must be a whole number
  // of bins (to 1e-9). Throws cdrheo::Error for a non-positive or
  // inconsistent d_max or bin.
  explicit PairCorrelation(double d_max = 5.0, double bin = 0.01);

  // Counts every pair of one configuration (O(N^2)).
  void add(const Grains& g, const LeesEdwardsCell& cell);

  double d_max() const { return d_max_; }
  double bin() const { return h_; }
  std::size_t bins() const { return counts_.size(); }
  std::size_t configurations() const { return configs_; }

  std::vector<double> d() const;  // bin centres (k + 1/2) h
  std::vector<double> g() const;  // counts / expected; NaN before any add()
  // Pair counts per bin summed over the configurations, and the matching
  // ideal-gas expectation (the denominators of g).
  const std::vector<double>& counts() const { return counts_; }
  const std::vector<double>& expected() const { return expected_; }
  // Counting (Poisson) standard error of g per bin: sqrt(max(count, 1)) / expected.
  std::vector<double> g_error() const;

 private:
  double d_max_, h_;
  std::vector<double> counts_, expected_;
  std::size_t configs_ = 0;
};

// The two numbers Figure 3's text makes claims about.
struct PairCorrelationFeatures {
  double contact_peak = 0;       // max g over bin centres in [contact_lo, contact_hi]
  double contact_peak_d = 0;     // where
  double contact_peak_err = 0;   // counting error of that bin
  double contact_peak_count = 0; // pairs in that bin
  double max_dev_beyond = 0;     // max |g - 1| over bin centres d > beyond
  double max_dev_beyond_d = 0;   // where
  double max_err_beyond = 0;     // largest counting error of g among those bins
  std::size_t bins_beyond = 0;   // how many bins entered max_dev_beyond
};

// Throws cdrheo::Error if no bin centre falls in the contact window or beyond
// `beyond`, or if the correlation has no configuration.
PairCorrelationFeatures pair_correlation_features(const PairCorrelation& pc, double contact_lo = 0.95,
                                                  double contact_hi = 1.05, double beyond = 3.0);

}  // namespace cdrheo::measure
