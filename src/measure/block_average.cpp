#include "measure/block_average.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "base/error.hpp"

namespace cdrheo::measure {

namespace {

constexpr std::size_t kMinBlocks = 8;

struct Level {
  double error;
  double uncertainty;
};

// Standard error of the mean of y treated as independent samples, and the
// uncertainty of that estimate.
Level naive_error(const std::vector<double>& y) {
  const double n = static_cast<double>(y.size());
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= n;
  double var = 0.0;
  for (double v : y) var += (v - mean) * (v - mean);
  var /= n;
  const double err = std::sqrt(var / (n - 1.0));
  return {err, err / std::sqrt(2.0 * (n - 1.0))};
}

}  // namespace

MeanError block_average(const std::vector<double>& x) {
  const std::size_t n = x.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (n == 0) return {nan, nan, 0, 1};

  // Work on x - x[0]: better conditioned, and a constant series gives exactly
  // zero deviations (hence exactly zero error) at every level.
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = x[i] - x[0];
  double sum = 0.0;
  for (double v : y) sum += v;
  const double mean = x[0] + sum / static_cast<double>(n);
  if (n < 2) return {mean, nan, n, 1};
  if (n < kMinBlocks) return {mean, naive_error(y).error, n, 1};

  std::vector<Level> levels;
  while (y.size() >= kMinBlocks) {
    levels.push_back(naive_error(y));
    // Pair-average; an odd last sample is dropped.
    for (std::size_t i = 0; i < y.size() / 2; ++i) y[i] = 0.5 * (y[2 * i] + y[2 * i + 1]);
    y.resize(y.size() / 2);
  }

  for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
    if (levels[k + 1].error <= levels[k].error + levels[k].uncertainty)
      return {mean, levels[k].error, n, std::size_t{1} << k};
  }
  std::size_t best = 0;
  for (std::size_t k = 1; k < levels.size(); ++k)
    if (levels[k].error > levels[best].error) best = k;
  return {mean, levels[best].error, n, std::size_t{1} << best};
}

std::vector<double> slice_by(const std::vector<double>& key, const std::vector<double>& values,
                             double lo, double hi) {
  if (key.size() != values.size())
    throw Error("slice_by: key has " + std::to_string(key.size()) + " samples but values has " +
                std::to_string(values.size()));
  if (!(lo <= hi)) throw Error("slice_by: empty window [" + std::to_string(lo) + ", " +
                               std::to_string(hi) + "]");
  std::vector<double> out;
  for (std::size_t i = 0; i < key.size(); ++i)
    if (key[i] >= lo && key[i] <= hi) out.push_back(values[i]);
  return out;
}

}  // namespace cdrheo::measure
