#include "theory/stz.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "base/error.hpp"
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

// No yield stress: zeta = infinity, c = 1/zeta = 0.
constexpr double kInf = std::numeric_limits<double>::infinity();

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

// zeta = infinity: f = A sinh(kappa s). A = 2, kappa = 3 at s = 0.5:
// 2 sinh 1.5 = 4.2585589101896, f' = 2 * 3 cosh 1.5 = 14.114457691459.
// No stability limit: s* = 0, theta* = 0, and the inverse is asinh(y/A)/kappa.
TEST(Stz, NoYieldStressModelByHand) {
  const StzParams p{2.0, 3.0, kInf};
  EXPECT_NEAR(stz_rate(p, 0.5), 4.2585589101896, 1e-12);
  EXPECT_NEAR(stz_rate_ds(p, 0.5), 14.114457691459, 1e-11);
  const Vec3 g = stz_rate_grad(p, 0.5);
  EXPECT_NEAR(g[0], std::sinh(1.5), 1e-14);
  EXPECT_NEAR(g[1], 2 * 0.5 * std::cosh(1.5), 1e-14);
  EXPECT_EQ(g[2], 0.0);
  EXPECT_EQ(stz_yield_ratio(p), 0.0);
  EXPECT_EQ(stz_repose_angle(p), 0.0);
  const Vec3 gs = stz_yield_ratio_grad(p);
  EXPECT_EQ(gs[0], 0.0);
  EXPECT_EQ(gs[1], 0.0);
  EXPECT_EQ(gs[2], 0.0);
  EXPECT_EQ(stz_stress_ratio(p, 0.0), 0.0);  // every s > 0 flows
  EXPECT_NEAR(stz_stress_ratio(p, 4.2585589101896), 0.5, 1e-13);
  for (double s : {1e-4, 0.01, 0.3, 2.0, 50.0}) EXPECT_NEAR(stz_stress_ratio(p, stz_rate(p, s)), s, 1e-12 * s);
  // The finite-zeta branch tends to it: zeta = 1e12 differs by A cosh(kappa s)/(zeta s).
  EXPECT_NEAR(stz_rate({2.0, 3.0, 1e12}, 0.5), 4.2585589101896 - 2 * std::cosh(1.5) / 0.5e12, 1e-12);
  EXPECT_NEAR(stz_yield_ratio({2.0, 3.0, 1e12}), 1.0 / std::sqrt(3e12), 1e-12);
  EXPECT_THROW(stz_rate({2.0, 3.0, -kInf}, 0.5), cdrheo::Error);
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
    EXPECT_FALSE(f.at_boundary()) << "seed " << seed;  // c = 0.1 is 10+ standard errors from 0
    EXPECT_EQ(f.dof, 9);
    EXPECT_EQ(f.inv_zeta, f.inv_zeta_free);
    EXPECT_GT(f.inv_zeta_upper95, f.inv_zeta);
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

// Data from a model without yield stress (c = 0): the free best c falls on
// either side of 0. Where it is <= 0 the fit is the two-parameter one at
// c = 0, whose A, kappa must scatter about the truth by their errors (their
// pulls); everywhere the 95% upper limit on c covers the true 0 and sits
// where the profile chi2 has risen by 2.7055 over the constrained minimum.
TEST(Stz, NoYieldStressDataGiveTheBoundaryFit) {
  const StzParams truth{1.5, 6.0, kInf};
  double pull2 = 0, chi2_per_dof = 0;
  int n_pulls = 0, boundary = 0;
  const int sets = 40;
  for (int seed = 1; seed <= sets; ++seed) {
    const StzData d = synthetic(truth, 300 + seed, 0.006, 0.01);
    const StzFit f = fit_stz(d);
    EXPECT_GE(f.inv_zeta_upper95, 0.0);  // covers the truth c = 0
    // The limit's chi2 surface (free-fit weights) has risen by 2.7055 from its minimum over c >= 0.
    const double c_ref = std::max(f.inv_zeta_free, 0.0);
    const double chi2_ref = profile_stz(d, c_ref, f.sigma_eff_free).chi2;
    EXPECT_NEAR(profile_stz(d, f.inv_zeta_upper95, f.sigma_eff_free).chi2 - chi2_ref, 2.705543454095404, 1e-5)
        << "seed " << seed;
    // It is the first crossing: halfway to it the surface has risen, by less than 2.7055.
    const double rise = profile_stz(d, (c_ref + f.inv_zeta_upper95) / 2, f.sigma_eff_free).chi2 - chi2_ref;
    EXPECT_GT(rise, 0.0) << "seed " << seed;
    EXPECT_LT(rise, 2.705543454095404) << "seed " << seed;
    EXPECT_NEAR(f.zeta_lower95, 1.0 / f.inv_zeta_upper95, 1e-12 * f.zeta_lower95);
    EXPECT_GT(f.s_star_upper95, f.s_star);
    if (!f.at_boundary()) {
      EXPECT_GT(f.inv_zeta_free, 0.0);
      continue;
    }
    ++boundary;
    EXPECT_LE(f.inv_zeta_free, 0.0);
    EXPECT_EQ(f.inv_zeta, 0.0);
    EXPECT_EQ(f.inv_zeta_err, 0.0);
    EXPECT_TRUE(std::isinf(f.p.zeta) && f.p.zeta > 0);
    EXPECT_EQ(f.dof, 10);
    EXPECT_EQ(f.s_star, 0.0);
    EXPECT_EQ(f.theta_star, 0.0);
    // The boundary fit is the (effective-variance) profile at c = 0.
    const StzProfilePoint at0 = profile_stz(d, 0.0);
    EXPECT_NEAR(at0.chi2, f.chi2, 1e-9 * (1 + f.chi2));
    EXPECT_NEAR(at0.A, f.p.A, 1e-6 * f.err[0]);
    EXPECT_NEAR(at0.kappa, f.p.kappa, 1e-6 * f.err[1]);
    const double pA = (f.p.A - truth.A) / f.err[0], pk = (f.p.kappa - truth.kappa) / f.err[1];
    for (double q : {pA, pk}) {
      EXPECT_LT(std::abs(q), 3.5) << "seed " << seed;
      pull2 += q * q;
      ++n_pulls;
    }
    chi2_per_dof += f.chi2 / f.dof;
    // Every s > 0 flows: the fitted inverse reaches s = 0 at rate 0.
    EXPECT_EQ(stz_stress_ratio(f.p, 0.0), 0.0);
  }
  // About half the sets on each side of c = 0.
  EXPECT_GE(boundary, 10);
  EXPECT_LE(boundary, 30);
  EXPECT_GT(pull2 / n_pulls, 0.5);
  EXPECT_LT(pull2 / n_pulls, 1.6);
  EXPECT_GT(chi2_per_dof / boundary, 0.6);
  EXPECT_LT(chi2_per_dof / boundary, 1.4);
}

// Coverage of the upper limit for a small true c = 0.02 (about 1.2 of its
// standard errors from 0, so both regions occur): c <= upper limit in
// about 95% of the sets (measured 386 of 400; binomial: of 60 sets at
// least 52 with probability > 99%).
TEST(Stz, UpperLimitOnInverseZetaCovers) {
  const StzParams truth{1.5, 6.0, 50.0};
  int covered = 0, boundary = 0;
  const int sets = 60;
  for (int seed = 1; seed <= sets; ++seed) {
    const StzFit f = fit_stz(synthetic(truth, 500 + seed, 0.006, 0.01));
    covered += 1.0 / truth.zeta <= f.inv_zeta_upper95;
    boundary += f.at_boundary();
  }
  EXPECT_GE(covered, 52);
  EXPECT_GT(boundary, 0);
  EXPECT_LT(boundary, sets / 2);
}

// The profile rejects a negative or non-finite c and bad errors.
TEST(Stz, ProfileNeedsANonNegativeInverseZeta) {
  const StzData d = synthetic({1.5, 6.0, 10.0}, 1, 0.002, 0.03);
  EXPECT_NO_THROW(profile_stz(d, 0.0));
  EXPECT_THROW(profile_stz(d, -0.01), cdrheo::Error);
  EXPECT_THROW(profile_stz(d, NAN), cdrheo::Error);
  EXPECT_THROW(profile_stz(d, 0.0, std::vector<double>(d.s.size() - 1, 0.1)), cdrheo::Error);
  EXPECT_THROW(profile_stz(d, 0.0, std::vector<double>(d.s.size(), 0.0)), cdrheo::Error);
  // With the fit's own effective errors held fixed, the profile at the fitted c is the fit.
  const StzFit f = fit_stz(d);
  EXPECT_NEAR(profile_stz(d, f.inv_zeta, f.sigma_eff).chi2, f.chi2, 1e-8 * f.chi2);
}

// The paper preset's mu = 0.4 shear points (README results, 2026-12-16:
// sigma/p, gd/sqrt(T), errors rounded to two digits). Their branch is nearly
// straight, so the minimum lies far along the A-kappa valley (A = 3.4 +- 6.3,
// kappa = 0.34 +- 0.61 on the unrounded data): a 500-iteration cap stopped
// the fit there and failed figure 14. It must converge, inside the physical
// region, with A undetermined by its error.
TEST(Stz, NearlyStraightBranchConverges) {
  const double pts[][4] = {
      {0.6273, 0.0024, 0.6881, 0.0056}, {0.609, 0.0016, 0.6563, 0.0045},  {0.5835, 0.0018, 0.6043, 0.0048},
      {0.5658, 0.0018, 0.5772, 0.0045}, {0.5381, 0.0016, 0.554, 0.0022},   {0.5091, 0.0017, 0.5126, 0.0028},
      {0.4619, 0.0015, 0.4563, 0.0018}, {0.4299, 0.0016, 0.4235, 0.0029},  {0.4001, 0.0023, 0.3818, 0.0024},
      {0.3633, 0.0015, 0.3261, 0.0025}, {0.3224, 0.0017, 0.2549, 0.0024},
  };
  StzData d;
  for (const auto& p : pts) {
    d.s.push_back(p[0]);
    d.s_err.push_back(p[1]);
    d.y.push_back(p[2]);
    d.y_err.push_back(p[3]);
  }
  const StzFit f = fit_stz(d);
  EXPECT_FALSE(f.at_boundary());
  EXPECT_GT(f.p.A, 1.0);      // far along the valley: A sinh(kappa s) ~ A kappa s
  EXPECT_LT(f.p.kappa, 1.0);
  EXPECT_GT(f.err[0], f.p.A);  // A itself undetermined
  EXPECT_GT(f.chi2, 30.0);     // 45 on the unrounded data, 8 dof
  EXPECT_LT(f.chi2, 60.0);
}
