// The statistics of measure/statistics.hpp on hand-checked values: the
// documented summation order of the mean, the sample SD, the upper median,
// shared ranks for ties and Spearman's correlation with and without ties.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "base/error.hpp"
#include "measure/statistics.hpp"

namespace m = cdrheo::measure;

TEST(Statistics, MeanSumsLeftToRightFromZero) {
  EXPECT_EQ(m::mean({1, 2, 3, 4}), 2.5);
  // 1e16 + 1 rounds back to 1e16, so left to right the 1 is lost; any other
  // order (pairwise, or -1e16 first) would give 1/3.
  EXPECT_EQ(m::mean({1e16, 1, -1e16}), 0.0);
  EXPECT_EQ(m::mean({0.1, 0.2, 0.3}), ((0.0 + 0.1) + 0.2 + 0.3) / 3);
  EXPECT_TRUE(std::isnan(m::mean({})));
}

TEST(Statistics, SampleStandardDeviation) {
  // mean 5, squared deviations 9 1 1 1 0 0 4 16 = 32, over n - 1 = 7.
  EXPECT_DOUBLE_EQ(m::sd({2, 4, 4, 4, 5, 5, 7, 9}), std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(m::sd({1, 3}), std::sqrt(2.0));
  EXPECT_EQ(m::sd({5}), 0.0);
  EXPECT_EQ(m::sd({}), 0.0);
}

TEST(Statistics, UpperMedian) {
  EXPECT_EQ(m::upper_median({3, 1, 2}), 2.0);
  EXPECT_EQ(m::upper_median({4, 1, 3, 2}), 3.0);  // the upper of 2 and 3
  EXPECT_EQ(m::upper_median({7}), 7.0);
  EXPECT_THROW(m::upper_median({}), cdrheo::Error);
}

TEST(Statistics, RanksShareTheMeanRankOfTies) {
  EXPECT_EQ(m::ranks({30, 10, 20}), (std::vector<double>{2, 0, 1}));
  EXPECT_EQ(m::ranks({3, 1, 3, 2}), (std::vector<double>{2.5, 0, 2.5, 1}));
  EXPECT_EQ(m::ranks({10, 20, 20, 20, 5}), (std::vector<double>{1, 3, 3, 3, 0}));
  EXPECT_EQ(m::ranks({7, 7, 7}), (std::vector<double>{1, 1, 1}));
  EXPECT_TRUE(m::ranks({}).empty());
}

TEST(Statistics, SpearmanOnHandCheckedLists) {
  // No ties: ranks 0..4 and 1 0 3 2 4, about the mean 2: sum of products 8,
  // sums of squares 10 and 10 (= 1 - 6 sum d^2 / (n (n^2 - 1)) = 1 - 24/120).
  EXPECT_DOUBLE_EQ(m::spearman({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}), 0.8);
  // A tie: ranks of 5 6 7 8 7 are 0 1 2.5 4 2.5; deviations -2 -1 .5 2 .5
  // against -2 -1 0 1 2: products 8, squares 10 and 9.5.
  EXPECT_DOUBLE_EQ(m::spearman({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7}), 8.0 / std::sqrt(95.0));
  // Only the order counts: any increasing map gives 1, a decreasing one -1.
  const std::vector<double> x = {0.3, -1.2, 2.5, 0.0, 7.0, 1.1};
  std::vector<double> ex, neg;
  for (double v : x) {
    ex.push_back(std::exp(v));
    neg.push_back(-v * v * v);
  }
  EXPECT_DOUBLE_EQ(m::spearman(x, ex), 1.0);
  EXPECT_DOUBLE_EQ(m::spearman(x, neg), -1.0);
  EXPECT_TRUE(std::isnan(m::spearman({1, 2, 3}, {4, 4, 4})));
  EXPECT_THROW(m::spearman({1, 2}, {1, 2, 3}), cdrheo::Error);
}
