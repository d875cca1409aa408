// Batch means, the error shear runs store: hand-checked batches (uneven
// lengths, every sample counted), the mean block_average gives to the bit,
// the fallback below two samples per batch, and the case it exists for: a
// fast noise over a slow mode, where blocking's first plateau is the fast
// one and its error comes out too small.
#include "measure/batch_means.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "base/error.hpp"
#include "measure/block_average.hpp"

using namespace cdrheo::measure;

namespace {

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform(rng), u2 = uniform(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace

TEST(BatchMeans, UnevenBatchesCountEverySample) {
  // 17 samples in 8 batches: [0,2) [2,4) ... [12,14) [14,17); batch b holds b.
  std::vector<double> x;
  for (int b = 0; b < 7; ++b) x.insert(x.end(), 2, b);
  x.insert(x.end(), 3, 7.0);
  const MeanError e = batch_means(x);
  EXPECT_DOUBLE_EQ(e.error, std::sqrt(6.0 / 8.0));  // SD of 0..7 is sqrt(6)
  EXPECT_DOUBLE_EQ(e.mean, 63.0 / 17.0);
  EXPECT_EQ(e.n, 17u);
  EXPECT_EQ(e.block_size, 2u);
}

TEST(BatchMeans, MeanIsBlockAveragesAndConstantHasNoError) {
  std::mt19937_64 rng(7);
  std::vector<double> x(1001);
  for (auto& v : x) v = 3.0 + 0.1 * normal(rng);
  EXPECT_EQ(batch_means(x).mean, block_average(x).mean);  // bit for bit
  EXPECT_EQ(batch_means(std::vector<double>(64, 0.3)).error, 0.0);
}

TEST(BatchMeans, FewSamplesFallBackToBlocking) {
  const std::vector<double> x = {1, 4, 2, 8, 5, 7, 1, 4, 2, 8, 5, 7, 3, 3, 9};  // 15 < 16
  const MeanError a = batch_means(x), b = block_average(x);
  EXPECT_EQ(a.error, b.error);
  EXPECT_EQ(a.block_size, b.block_size);
  EXPECT_THROW(batch_means(x, 1), cdrheo::Error);
}

TEST(BatchMeans, SeesTheSlowModeBlockingMisses) {
  // x = fast white noise (SD 1) + a weak slow AR(1) mode (phi = 0.99, SD
  // 0.1, tau_int = (1 + phi) / (2 (1 - phi)) = 99.5 samples, 82 correlation
  // times in the series): the slow mode is 2/3 of the variance of the mean,
  // (1 + 0.01 * 2 tau) / n, but too weak to lift blocking's error curve
  // beyond its uncertainty. RMS over 16 seeds: batch means within 20% (7 dof
  // each: the rms over 16 is known to 7%; measured 0.95), blocking 0.58.
  const std::size_t n = 1 << 14;
  const double phi = 0.99, slow_sd = 0.1, tau = (1 + phi) / (2 * (1 - phi));
  const double exact = std::sqrt((1.0 + slow_sd * slow_sd * 2 * tau) / static_cast<double>(n));
  double batch2 = 0, block2 = 0;
  const int seeds = 16;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    std::vector<double> x(n);
    const double kick = slow_sd * std::sqrt(1 - phi * phi);
    double y = slow_sd * normal(rng);
    for (auto& v : x) {
      y = phi * y + kick * normal(rng);
      v = y + normal(rng);
    }
    batch2 += std::pow(batch_means(x).error, 2) / seeds;
    block2 += std::pow(block_average(x).error, 2) / seeds;
  }
  EXPECT_NEAR(std::sqrt(batch2) / exact, 1.0, 0.2);
  EXPECT_LT(std::sqrt(block2) / exact, 0.75);
}
