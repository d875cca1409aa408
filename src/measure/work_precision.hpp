#pragma once
// Pieces of a work-precision comparison: the deviation of a measured steady
// value from a reference with its statistical weight, and the Pareto front
// of (cost, error) pairs.
#include <cstddef>
#include <vector>

#include "measure/block_average.hpp"

namespace cdrheo::measure {

// (a - ref) / ref with its standard error from both error bars, and
// z = (a - ref) / sqrt(se_a^2 + se_ref^2): |z| below ~2 is noise (runs that
// diverge chaotically differ by their statistics), large |z| a bias.
struct Deviation {
  double rel = 0;      // relative difference
  double rel_err = 0;  // its standard error, relative to |ref|
  double z = 0;
};
Deviation deviation(const MeanError& a, const MeanError& ref);

// Over several quantities: the largest |rel| with its standard error, and the
// largest |z| (non-finite z skipped), the cell's summary error.
struct Worst {
  double err = 0, err_se = 0, max_abs_z = 0;
};
Worst worst_of(const std::vector<Deviation>& devs);

// Mean of values[i] over the rows with lo < key[i] <= hi (NaN if none).
double window_mean(const std::vector<double>& key, const std::vector<double>& values, double lo, double hi);

// Which points are on the Pareto front of lower cost and lower error: no
// other point is at most as costly and at most as wrong, and better in one.
// Points with a non-finite cost or error are never on it.
std::vector<bool> pareto_front(const std::vector<double>& cost, const std::vector<double>& error);

}  // namespace cdrheo::measure
