#pragma once
// The pair correlation g(d) of a shear point's snapshots (figure 3), pooled
// over the snapshots, with how much it scatters between them: against the
// counting (Poisson) errors beyond d = `beyond`, and for the contact peak.
// Also g in bins `coarse` times wider, with its features beyond `beyond`.
#include <cstddef>
#include <vector>

#include "measure/pair_correlation.hpp"
#include "run/shear_point.hpp"

namespace cdrheo::app {

struct PointPairCorrelation {
  measure::PairCorrelation pooled;
  measure::PairCorrelationFeatures features;  // of the pooled g
  std::size_t snapshots = 0;
  // Over the bins beyond `beyond`: the rms of (g_snapshot - g_pooled) /
  // (Poisson error of one snapshot), corrected by sqrt(ns / (ns - 1)) for
  // the pooled mean; about 1 if the pair counts are Poisson (1 for a single
  // snapshot).
  double noise_ratio = 1;
  double peak_sd = 0;  // snapshot-to-snapshot SD of the contact peak
  double peak_se = 0;  // its standard error, peak_sd / sqrt(ns)
  std::vector<double> coarse_d, coarse_g;     // bin centres and g of the wide bins
  measure::PairCorrelationFeatures coarse;    // beyond `beyond` only: max_dev_beyond(_d), max_err_beyond, bins_beyond
};

PointPairCorrelation point_pair_correlation(const ShearPointResult& r, double d_max, double bin,
                                            std::size_t coarse = 10, double beyond = 3.0);

}  // namespace cdrheo::app
