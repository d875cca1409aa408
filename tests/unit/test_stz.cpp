#include "theory/stz.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "theory/energy_balance.hpp"

namespace {

using namespace cdrheo::theory;

// A = 2, kappa = 3, zeta = 5 at s = 0.5: kappa s = 1.5,
// sinh 1.5 = 2.1292794550948, cosh 1.5 = 2.3524096152432, zeta s = 2.5:
// f = 2 (2.1292794550948 - 2.3524096152432 / 2.5) = 2.3766312179950;
// f' = 2 (3 cosh - 3 sinh / 2.5 + cosh / 1.25) = 12.768042383621.
const StzParams kHand{2.0, 3.0, 5.0};

// kappa = 2, zeta = 1 / (0.5 tanh 1) = 2.6260705709987: then
// zeta s tanh(kappa s) = 1 exactly at s = 0.5, theta* = atan 0.5 = 26.565 deg.
const StzParams kYieldHalf{1.7, 2.0, 2.6260705709986630};

double normal(cdrheo::Rng& rng) {
  const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();  // u1 in (0, 1]
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// Synthetic steady points on the curve of `truth`, noise on both coordinates.
StzData synthetic(const StzParams& truth, std::uint64_t seed, double s_err, double y_rel_err) {
  cdrheo::Rng rng(seed);
  StzData d;
  for (int k = 0; k < 12; ++k) {
    const double s = 0.17 + 0.025 * k;
    const double y = stz_rate(truth, s);
    const double ey = y_rel_err * y + 0.02;
    d.s.push_back(s + s_err * normal(rng));
    d.s_err.push_back(s_err);
    d.y.push_back(y + ey * normal(rng));
    d.y_err.push_back(ey);
  }
  return d;
}

}  // namespace

TEST(Stz, RelationMatchesHandValues) {
  EXPECT_NEAR(stz_rate(kHand, 0.5), 2.3766312179950, 1e-12);
  EXPECT_NEAR(stz_rate_ds(kHand, 0.5), 12.768042383621, 1e-11);
}

TEST(Stz, GradientMatchesFiniteDifferences) {
  const Vec3 g = stz_rate_grad(kHand, 0.4);
  const double h = 1e-6;
  const StzParams pa{kHand.A + h, kHand.kappa, kHand.zeta}, ma{kHand.A - h, kHand.kappa, kHand.zeta};
  const StzParams pk{kHand.A, kHand.kappa + h, kHand.zeta}, mk{kHand.A, kHand.kappa - h, kHand.zeta};
  const StzParams pz{kHand.A, kHand.kappa, kHand.zeta + h}, mz{kHand.A, kHand.kappa, kHand.zeta - h};
  EXPECT_NEAR(g[0], (stz_rate(pa, 0.4) - stz_rate(ma, 0.4)) / (2 * h), 1e-7);
  EXPECT_NEAR(g[1], (stz_rate(pk, 0.4) - stz_rate(mk, 0.4)) / (2 * h), 1e-7);
  EXPECT_NEAR(g[2], (stz_rate(pz, 0.4) - stz_rate(mz, 0.4)) / (2 * h), 1e-7);
  EXPECT_NEAR(stz_rate_ds(kHand, 0.4), (stz_rate(kHand, 0.4 + h) - stz_rate(kHand, 0.4 - h)) / (2 * h), 1e-6);
}

TEST(Stz, StabilityLimitAndReposeAngleByHand) {
  EXPECT_NEAR(stz_yield_ratio(kYieldHalf), 0.5, 1e-13);
  EXPECT_NEAR(stz_repose_angle(kYieldHalf) * 180 / std::numbers::pi, 26.565051177078, 1e-9);
  // The limit is where the flowing branch reaches zero rate.
  EXPECT_NEAR(stz_rate(kYieldHalf, 0.5), 0.0, 1e-13);
  EXPECT_LT(stz_rate(kYieldHalf, 0.49), 0.0);
  EXPECT_GT(stz_rate(kYieldHalf, 0.51), 0.0);
  // Gradient of s* by implicit differentiation against finite differences.
  const Vec3 g = stz_yield_ratio_grad(kYieldHalf);
  const double h = 1e-6;
  StzParams pk = kYieldHalf, mk = kYieldHalf, pz = kYieldHalf, mz = kYieldHalf;
  pk.kappa += h, mk.kappa -= h, pz.zeta += h, mz.zeta -= h;
  EXPECT_EQ(g[0], 0.0);
  EXPECT_NEAR(g[1], (stz_yield_ratio(pk) - stz_yield_ratio(mk)) / (2 * h), 1e-7);
  EXPECT_NEAR(g[2], (stz_yield_ratio(pz) - stz_yield_ratio(mz)) / (2 * h), 1e-7);
}

TEST(Stz, InverseOnTheFlowingBranch) {
  EXPECT_NEAR(stz_stress_ratio(kHand, 2.3766312179950), 0.5, 1e-12);
  EXPECT_NEAR(stz_stress_ratio(kYieldHalf, 0.0), 0.5, 1e-13);
  for (double s : {0.51, 0.6, 1.0, 3.0, 20.0}) EXPECT_NEAR(stz_stress_ratio(kYieldHalf, stz_rate(kYieldHalf, s)), s, 1e-11 * s);
}

TEST(Stz, BadInputsAreRejected) {
  EXPECT_THROW(stz_rate({0.0, 1, 1}, 0.3), cdrheo::Error);
  EXPECT_THROW(stz_rate({1, -1, 1}, 0.3), cdrheo::Error);
  EXPECT_THROW(stz_rate({1, 1, NAN}, 0.3), cdrheo::Error);
  EXPECT_THROW(stz_rate(kHand, 0.0), cdrheo::Error);
  EXPECT_THROW(stz_rate(kHand, 1e4), cdrheo::Error);  // sinh would overflow
  EXPECT_THROW(stz_stress_ratio(kHand, -0.1), cdrheo::Error);
  EXPECT_THROW(stz_stress_ratio(kHand, INFINITY), cdrheo::Error);
  EXPECT_THROW(stz_yield_ratio({1, 0, 1}), cdrheo::Error);

  StzData d = synthetic({1.5, 6.0, 10.0}, 1, 0.002, 0.03);
  EXPECT_NO_THROW(fit_stz(d));  // the base case is valid: each variant below breaks one thing
  StzData few = d;
  few.s.resize(3), few.s_err.resize(3), few.y.resize(3), few.y_err.resize(3);
  EXPECT_THROW(fit_stz(few), cdrheo::Error);
  StzData ragged = d;
  ragged.y_err.pop_back();
  EXPECT_THROW(fit_stz(ragged), cdrheo::Error);
  StzData zero_err = d;
  zero_err.y_err[2] = 0;
  EXPECT_THROW(fit_stz(zero_err), cdrheo::Error);
  StzData negative = d;
  negative.s[0] = -0.1;
  EXPECT_THROW(fit_stz(negative), cdrheo::Error);
  StzData nan_point = d;
  nan_point.y[4] = NAN;
  EXPECT_THROW(fit_stz(nan_point), cdrheo::Error);
  // A rate that falls with sigma/p has no STZ description (A or zeta would be negative).
  StzData falling = d;
  for (std::size_t k = 0; k < falling.y.size(); ++k) falling.y[k] = 5.0 - 8.0 * falling.s[k];
  EXPECT_THROW(fit_stz(falling), cdrheo::Error);
}

// Pulls (fit - truth) / error over many synthetic data sets: each within 3.5
// standard errors, and their mean square near 1 (the errors are honest); the
// mean chi2/dof near 1 shows the effective variance accounts for the noise
// in sigma/p, which here dominates the error budget.
TEST(Stz, FitRecoversKnownParametersWithinErrors) {
  const StzParams truth{1.5, 6.0, 10.0};
  double pull2 = 0, chi2_per_dof = 0;
  int n_pulls = 0;
  const int sets = 20;
  for (int seed = 1; seed <= sets; ++seed) {
    const StzData d = synthetic(truth, 100 + seed, 0.006, 0.01);
    const StzFit f = fit_stz(d);
    const Vec3 pulls{(f.p.A - truth.A) / f.err[0], (f.p.kappa - truth.kappa) / f.err[1],
                     (f.p.zeta - truth.zeta) / f.err[2]};
    for (double q : pulls) {
      EXPECT_LT(std::abs(q), 3.5) << "seed " << seed;
      pull2 += q * q;
      ++n_pulls;
    }
    EXPECT_EQ(f.dof, 9);
    chi2_per_dof += f.chi2 / f.dof / sets;
    const double s_star = stz_yield_ratio(truth);
    EXPECT_LT(std::abs(f.s_star - s_star), 3.5 * f.s_star_err) << "seed " << seed;
  }
  EXPECT_GT(pull2 / n_pulls, 0.5);
  EXPECT_LT(pull2 / n_pulls, 1.6);
  EXPECT_GT(chi2_per_dof, 0.7);
  EXPECT_LT(chi2_per_dof, 1.3);
}

// Without noise the fit lands on the truth, whatever the starting grid picked.
TEST(Stz, FitIsExactOnNoiselessData) {
  const StzParams truth{0.8, 4.0, 20.0};
  StzData d = synthetic(truth, 7, 0.004, 0.02);
  for (std::size_t k = 0; k < d.s.size(); ++k) {
    d.s[k] = 0.13 + 0.03 * static_cast<double>(k);
    d.y[k] = stz_rate(truth, d.s[k]);
  }
  const StzFit f = fit_stz(d);
  EXPECT_NEAR(f.p.A, truth.A, 1e-6 * truth.A);
  EXPECT_NEAR(f.p.kappa, truth.kappa, 1e-6 * truth.kappa);
  EXPECT_NEAR(f.p.zeta, truth.zeta, 1e-6 * truth.zeta);
  EXPECT_LT(f.chi2, 1e-10);
}

// The steady balance inverts the definition of alpha: a state with sigma,
// p, T and gd (alpha = <R> sigma gd / T^1.5) gives back its own T/p.
TEST(EnergyBalance, SteadyTOverPInvertsAlpha) {
  const double R = 0.7, sigma = 3.0, p = 11.0, T = 0.9, gd = 1.3;
  const double alpha = R * sigma * gd / std::pow(T, 1.5);
  EXPECT_NEAR(cdrheo::theory::steady_T_over_p(R, sigma / p, gd / std::sqrt(T), alpha), T / p, 1e-14);
  // By hand: 0.7 * 0.4 * 0.5 / 2 = 0.07.
  EXPECT_NEAR(cdrheo::theory::steady_T_over_p(0.7, 0.4, 0.5, 2.0), 0.07, 1e-15);
  EXPECT_THROW(cdrheo::theory::steady_T_over_p(0.7, 0.4, 0.5, 0.0), cdrheo::Error);
  EXPECT_THROW(cdrheo::theory::steady_T_over_p(0.7, -0.4, 0.5, 2.0), cdrheo::Error);
  EXPECT_THROW(cdrheo::theory::steady_T_over_p(0.7, 0.4, NAN, 2.0), cdrheo::Error);
}
