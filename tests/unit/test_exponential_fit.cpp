// The exponential fit of figure 13: exact data give back a and b with
// chi2 = 0 (p = 1); for noisy data the p-value is the chi-square tail,
// checked against its closed form for 2 degrees of freedom, exp(-chi2 / 2).
#include <gtest/gtest.h>

#include <cmath>

#include "base/error.hpp"
#include "theory/exponential_fit.hpp"

using namespace cdrheo;

TEST(ExponentialFit, ExactDataAndThePValue) {
  std::vector<double> x = {0.6, 0.7, 0.8, 0.9}, y, e;
  for (double v : x) {
    y.push_back(0.02 * std::exp(5.0 * v));
    e.push_back(0.01 * y.back());
  }
  const theory::ExponentialFit exact = theory::fit_exponential(x, y, e);
  EXPECT_NEAR(exact.a, 0.02, 1e-12);
  EXPECT_NEAR(exact.b, 5.0, 1e-10);
  EXPECT_NEAR(exact.chi2, 0.0, 1e-16);
  EXPECT_EQ(exact.dof, 2);
  EXPECT_NEAR(exact.p_value, 1.0, 1e-12);

  y[1] *= 1.03;  // a 3-sigma outlier
  y[2] *= 0.99;
  const theory::ExponentialFit noisy = theory::fit_exponential(x, y, e);
  EXPECT_GT(noisy.chi2, 4.0);
  EXPECT_NEAR(noisy.p_value, std::exp(-noisy.chi2 / 2.0), 1e-12);
  EXPECT_THROW(theory::fit_exponential({1, 2}, {1, 2}, {0.1, 0.1}), Error);
}
