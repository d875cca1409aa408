#include "measure/block_average.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "base/error.hpp"

namespace {

using cdrheo::measure::block_average;

// Own uniform/normal conversion: std::normal_distribution differs between
// standard libraries, these bits do not.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform(rng);  // (0, 1]: log is finite
  const double u2 = uniform(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace

TEST(BlockAverage, WhiteNoiseMatchesSigmaOverSqrtN) {
  const double sigma = 2.0;
  const std::size_t n = 1 << 16;
  for (std::uint64_t seed : {1, 2, 3}) {
    std::mt19937_64 rng(seed);
    std::vector<double> x(n);
    for (auto& v : x) v = 5.0 + sigma * normal(rng);
    const auto r = block_average(x);
    EXPECT_EQ(r.n, n);
    EXPECT_NEAR(r.error, sigma / std::sqrt(double(n)), 0.15 * sigma / std::sqrt(double(n))) << "seed " << seed;
    EXPECT_NEAR(r.mean, 5.0, 4 * sigma / std::sqrt(double(n)));
  }
}

TEST(BlockAverage, Ar1MatchesAnalyticCorrelatedError) {
  const double a = 0.9, noise = 1.0;
  const double sigma_x = noise / std::sqrt(1.0 - a * a);
  const std::size_t n = 1 << 17;
  const double expected = sigma_x * std::sqrt((1.0 + a) / (1.0 - a) / double(n));
  for (std::uint64_t seed : {7, 8, 9}) {
    std::mt19937_64 rng(seed);
    std::vector<double> x(n);
    x[0] = sigma_x * normal(rng);  // start in the stationary distribution
    for (std::size_t k = 1; k < n; ++k) x[k] = a * x[k - 1] + noise * normal(rng);
    const auto r = block_average(x);
    EXPECT_NEAR(r.error, expected, 0.25 * expected) << "seed " << seed;
    EXPECT_GT(r.block_size, 1u);  // correlations were noticed
  }
}

TEST(BlockAverage, ConstantSeriesHasZeroError) {
  const std::vector<double> x(1000, 0.1);
  const auto r = block_average(x);
  EXPECT_EQ(r.mean, 0.1);
  EXPECT_EQ(r.error, 0.0);
}

TEST(BlockAverage, ShortSeriesDoesNotCrash) {
  const auto r3 = block_average({1.0, 2.0, 4.0});
  EXPECT_EQ(r3.n, 3u);
  EXPECT_DOUBLE_EQ(r3.mean, 7.0 / 3.0);
  EXPECT_TRUE(std::isfinite(r3.error));
  EXPECT_TRUE(std::isnan(block_average({1.0}).error));
  EXPECT_EQ(block_average({1.0}).mean, 1.0);
  EXPECT_TRUE(std::isnan(block_average({}).error));
}

TEST(BlockAverage, SliceByKeepsClosedWindow) {
  const std::vector<double> strain{0.0, 0.5, 1.0, 1.5, 2.0};
  const std::vector<double> p{10, 11, 12, 13, 14};
  EXPECT_EQ(cdrheo::measure::slice_by(strain, p, 0.5, 1.5), (std::vector<double>{11, 12, 13}));
  EXPECT_TRUE(cdrheo::measure::slice_by(strain, p, 3.0, 4.0).empty());
  EXPECT_THROW(cdrheo::measure::slice_by(strain, {1.0}, 0.0, 1.0), cdrheo::Error);
  EXPECT_THROW(cdrheo::measure::slice_by(strain, p, 2.0, 1.0), cdrheo::Error);
}
