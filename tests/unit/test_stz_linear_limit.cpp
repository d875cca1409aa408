// The STZ family's edge kappa -> 0, y = a s - b / s (theory/stz_linear_limit.hpp).
#include "theory/stz_linear_limit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "base/error.hpp"

namespace {

using namespace cdrheo::theory;

StzData on_curve(double a, double b) {
  StzData d;
  for (double s = 0.30; s < 0.62; s += 0.04) {
    d.s.push_back(s);
    d.s_err.push_back(0.002);
    d.y.push_back(a * s - b / s);
    d.y_err.push_back(0.003);
  }
  return d;
}

TEST(StzLinearLimit, ExactOnNoiselessData) {
  const StzLinearLimit L = fit_stz_linear_limit(on_curve(1.1, 0.03));
  EXPECT_NEAR(L.a, 1.1, 1e-12);
  EXPECT_NEAR(L.b, 0.03, 1e-12);
  EXPECT_NEAR(L.s_star, std::sqrt(0.03 / 1.1), 1e-12);
  EXPECT_LT(L.chi2, 1e-20);
  EXPECT_EQ(L.dof, 6);
  EXPECT_GT(L.a_err, 0);
  EXPECT_GT(L.b_err, 0);
}

// It is the limit of the family: a small kappa at fixed A kappa and A / zeta
// gives the same curve to O(kappa^2).
TEST(StzLinearLimit, IsTheFamilysEdge) {
  const double a = 1.1, b = 0.03, kappa = 1e-4, A = a / kappa;
  for (double s : {0.3, 0.45, 0.6}) EXPECT_NEAR(stz_rate({A, kappa, A / b}, s), a * s - b / s, 1e-7);
}

// A best b below 0 (no yield) is held at 0: one free parameter.
TEST(StzLinearLimit, NegativeBIsHeldAtZero) {
  const StzLinearLimit L = fit_stz_linear_limit(on_curve(1.0, -0.02));
  EXPECT_EQ(L.b, 0.0);
  EXPECT_EQ(L.s_star, 0.0);
  EXPECT_EQ(L.dof, 7);
  EXPECT_GT(L.chi2, 1.0);
}

TEST(StzLinearLimit, BadInputIsRefused) {
  StzData d = on_curve(1.0, 0.0);
  d.s.resize(2), d.s_err.resize(2), d.y.resize(2), d.y_err.resize(2);
  EXPECT_THROW(fit_stz_linear_limit(d), cdrheo::Error);
  EXPECT_THROW(fit_stz_linear_limit(on_curve(-1.0, 0.0)), cdrheo::Error);
  StzData zero = on_curve(1.0, 0.0);
  zero.s[3] = 0.0;  // would divide by zero
  EXPECT_THROW(fit_stz_linear_limit(zero), cdrheo::Error);
  StzData no_error = on_curve(1.0, 0.0);
  no_error.y_err[2] = 0.0;
  EXPECT_THROW(fit_stz_linear_limit(no_error), cdrheo::Error);
}

// The yield's error is what it claims: over 2000 noisy copies of points on a
// known curve (noise in both sigma/p and gd/sqrt(T), as measured points
// have), the scatter of s* matches the mean reported s_star_err (the SD of
// a 2000-sample SD is 1.6%), and s* is not biased beyond that.
TEST(StzLinearLimit, YieldErrorMatchesTheScatterOfCopies) {
  const StzData truth = on_curve(1.1, 0.03);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  const int copies = 2000;
  double sum = 0, sum2 = 0, sum_err = 0;
  for (int c = 0; c < copies; ++c) {
    StzData d = truth;
    for (std::size_t k = 0; k < d.s.size(); ++k) {
      d.s[k] += d.s_err[k] * g(rng);
      d.y[k] += d.y_err[k] * g(rng);
    }
    const StzLinearLimit L = fit_stz_linear_limit(d);
    sum += L.s_star, sum2 += L.s_star * L.s_star, sum_err += L.s_star_err;
  }
  const double mean = sum / copies, sd = std::sqrt(sum2 / copies - mean * mean), err = sum_err / copies;
  std::printf("[measured] s*: mean %.5f (truth %.5f), SD %.5f, mean reported error %.5f\n", mean,
              std::sqrt(0.03 / 1.1), sd, err);
  EXPECT_NEAR(sd / err, 1.0, 0.1);
  EXPECT_NEAR(mean, std::sqrt(0.03 / 1.1), 4 * sd / std::sqrt(copies) + 0.1 * sd);
}

// The paper study's mu = 0.4 fixed-volume sweep (N = 2500, nu = 0.60-0.80;
// sigma/p, gd/sqrt(T) and their errors as measured on 2026-12-24): the STZ
// chi2 falls along the edge towards kappa = 0 and the free fit finds no
// minimum; its failure reports the edge's fit. (If the fit learns to stop on
// the edge, this test changes with it.)
TEST(StzLinearLimit, PaperFrictionalSweepFailsTowardsTheEdge) {
  const double rows[][4] = {{0.61757, 0.00118, 0.64257, 0.00387}, {0.60292, 0.00143, 0.62306, 0.00292},
                            {0.58067, 0.00107, 0.60484, 0.00277}, {0.56575, 0.00106, 0.57963, 0.00206},
                            {0.53761, 0.00090, 0.54537, 0.00253}, {0.50751, 0.00134, 0.51226, 0.00239},
                            {0.45999, 0.00224, 0.46604, 0.00238}, {0.43234, 0.00186, 0.42525, 0.00234},
                            {0.39936, 0.00091, 0.37780, 0.00218}, {0.36260, 0.00076, 0.32558, 0.00313},
                            {0.31858, 0.00207, 0.25264, 0.00215}};
  StzData d;
  for (const auto& r : rows) d.s.push_back(r[0]), d.s_err.push_back(r[1]), d.y.push_back(r[2]), d.y_err.push_back(r[3]);
  const StzLinearLimit L = fit_stz_linear_limit(d);
  std::printf("[measured] edge fit a = %.4f(%.4f), b = %.5f(%.5f), chi2 %.1f/%d, s* %.4f\n", L.a, L.a_err, L.b, L.b_err,
              L.chi2, L.dof, L.s_star);
  EXPECT_NEAR(L.s_star, 0.162, 0.002);
  EXPECT_NEAR(L.chi2, 40.8, 0.5);
  // Along the edge the held-1/zeta profile keeps falling as 1/zeta -> 0+ (it jumps up at 0, the exponential branch).
  EXPECT_LT(profile_stz(d, 0.002).chi2, profile_stz(d, 0.004).chi2);
  EXPECT_LT(profile_stz(d, 0.004).chi2, profile_stz(d, 0.008).chi2);
  try {
    fit_stz(d);
    ADD_FAILURE() << "the fit was expected to find no interior minimum";
  } catch (const StzFitFailed& e) {
    EXPECT_NE(std::string(e.what()).find("kappa -> 0"), std::string::npos) << e.what();
    EXPECT_TRUE(e.no_convergence());  // figure 17 then tests the edge
  }
}

}  // namespace
