#include "theory/stz.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "base/error.hpp"
#include "core/rng.hpp"
#include "theory/energy_balance.hpp"
#include "theory/stz_parametrisation.hpp"
#include "theory/stz_profile.hpp"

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
StzData synthetic(const StzParams& truth, std::uint64_t seed, double s_err, double y_rel_err, double y_abs_err = 0.02) {
  cdrheo::Rng rng(seed);
  StzData d;
  for (int k = 0; k < 12; ++k) {
    const double s = 0.17 + 0.025 * k;
    const double y = stz_rate(truth, s);
    const double ey = y_rel_err * y + y_abs_err;
    d.s.push_back(s + s_err * normal(rng));
    d.s_err.push_back(s_err);
    d.y.push_back(y + ey * normal(rng));
    d.y_err.push_back(ey);
  }
  return d;
}

// The paper preset's mu = 0.4 shear points (README results, 2026-12-16:
// sigma/p, gd/sqrt(T), errors rounded to two digits). Their branch is nearly
// straight over the data.
StzData paper_mu04_points() {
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
  return d;
}

// Largest |correlation| among the first n parameters of a covariance.
double max_abs_correlation(const Mat3& cov, int n) {
  const Mat3 r = correlation_matrix(cov);
  double m = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) m = std::max(m, std::abs(r[i][j]));
  return m;
}

bool inside(const StzInterval& i, double v) { return i.lo <= v && v <= i.hi; }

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

// The paper preset's mu = 0.4 points: the minimum lies far along the A-kappa
// valley (A = 3.4 +- 6.3, kappa = 0.34 +- 0.61 on the unrounded data), where
// a 500-iteration cap stopped the fit in (A, kappa, 1/zeta) and failed
// figure 14. It must converge, inside the physical region, with A
// undetermined by its error.
TEST(Stz, NearlyStraightBranchConverges) {
  const StzFit f = fit_stz(paper_mu04_points());
  EXPECT_FALSE(f.at_boundary());
  EXPECT_GT(f.p.A, 1.0);      // far along the valley: A sinh(kappa s) ~ A kappa s
  EXPECT_LT(f.p.kappa, 1.0);
  EXPECT_GT(f.err[0], f.p.A);  // A itself undetermined
  EXPECT_GT(f.chi2, 30.0);     // 45 on the unrounded data, 8 dof
  EXPECT_LT(f.chi2, 60.0);
}

// The pivots are the two-point Gauss nodes of the weights: the roots of the
// second orthogonal polynomial, so (s - s1)(s - s2) is orthogonal to 1 and s.
TEST(Stz, PivotsAreTheGaussNodesOfTheWeights) {
  const std::vector<double> s{0.2, 0.25, 0.31, 0.4, 0.42, 0.6}, w{1.0, 4.0, 2.0, 0.5, 3.0, 1.5};
  const StzPivots pv = stz_pivots(s, w);
  EXPECT_GT(pv.s1, s.front());
  EXPECT_LT(pv.s1, pv.s2);
  EXPECT_LT(pv.s2, s.back());
  double m0 = 0, m1 = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double p2 = (s[k] - pv.s1) * (s[k] - pv.s2);
    m0 += w[k] * p2, m1 += w[k] * s[k] * p2;
  }
  EXPECT_NEAR(m0, 0.0, 1e-14);
  EXPECT_NEAR(m1, 0.0, 1e-14);
  // Equal weights on two points: the nodes are the points themselves.
  const StzPivots two = stz_pivots({0.3, 0.5, 0.3, 0.5}, {1, 1, 1, 1});
  EXPECT_NEAR(two.s1, 0.3, 1e-14);
  EXPECT_NEAR(two.s2, 0.5, 1e-14);
  EXPECT_THROW(stz_pivots({0.3, 0.3, 0.3, 0.3}, {1, 1, 1, 1}), cdrheo::Error);
  EXPECT_THROW(stz_pivots({0.3, 0.4}, {1, 0}), cdrheo::Error);
}

// (u1, u2, kappa) <-> (A, kappa, c): a round trip, the closed-form Jacobian
// against finite differences, and the domain g(s1) > 0 (yield below s1).
TEST(Stz, PivotParametersMapToTheCurveAndBack) {
  const StzPivots pv{0.25, 0.40};
  const StzRaw p{1.5, 6.0, 0.03};
  for (const StzParametrisation par : {StzParametrisation{pv, true, 0.0}, StzParametrisation{pv, false, 0.03}}) {
    Vec3 q{};
    ASSERT_TRUE(par.from_raw(p, q));
    StzRaw back{};
    ASSERT_TRUE(par.to_raw(q, back));
    EXPECT_NEAR(back.A, p.A, 1e-13);
    EXPECT_NEAR(back.kappa, p.kappa, 1e-13);
    EXPECT_NEAR(back.c, p.c, 1e-14);
    const Mat3 T = par.raw_jacobian(p);
    for (int j = 0; j < par.size(); ++j) {
      Vec3 qp = q, qm = q;
      qp[j] += 1e-6, qm[j] -= 1e-6;
      StzRaw a{}, b{};
      ASSERT_TRUE(par.to_raw(qp, a) && par.to_raw(qm, b));
      EXPECT_NEAR(T[0][j], (a.A - b.A) / 2e-6, 1e-7);
      EXPECT_NEAR(T[1][j], (a.kappa - b.kappa) / 2e-6, 1e-7);
      EXPECT_NEAR(T[2][j], (a.c - b.c) / 2e-6, 1e-7);
    }
  }
  // u_i = ln f(s_i) by hand; the forward gradient inverts the free Jacobian.
  Vec3 q{};
  ASSERT_TRUE(pivot_params(p, pv, q));
  EXPECT_NEAR(q[0], std::log(1.5 * (std::sinh(1.5) - 0.03 * std::cosh(1.5) / 0.25)), 1e-14);
  EXPECT_NEAR(q[1], std::log(1.5 * (std::sinh(2.4) - 0.03 * std::cosh(2.4) / 0.40)), 1e-14);
  const Mat3 I = multiply(pivot_params_grad(p, pv), StzParametrisation{pv, true, 0.0}.raw_jacobian(p));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(I[i][j], i == j ? 1.0 : 0.0, 1e-12);
  // s* = 0.31, between the pivots: outside the free domain, inside the held-c one (level at s2).
  const double c_mid = 0.31 * std::tanh(6.0 * 0.31);
  Vec3 out{};
  EXPECT_FALSE(StzParametrisation({pv, true, 0.0}).from_raw({1.5, 6.0, c_mid}, out));
  EXPECT_TRUE(StzParametrisation({pv, false, c_mid}).from_raw({1.5, 6.0, c_mid}, out));
}

// The fit's own parameters are nearly uncorrelated where (A, kappa, 1/zeta)
// are not, and describe the same fit: propagated back, their covariance is
// the (A, kappa, 1/zeta) one. Paper preset mu = 0.4 (straight branch) and
// synthetic data with and without a yield stress (boundary: u1, u2 free).
TEST(Stz, PivotParametersAreWeaklyCorrelated) {
  const StzData straight = paper_mu04_points();
  const StzData yield = synthetic({1.5, 6.0, 10.0}, 101, 0.006, 0.01);
  const StzData no_yield = synthetic({1.5, 6.0, kInf}, 301, 0.006, 0.01);
  for (const StzData* d : {&straight, &yield, &no_yield}) {
    const StzFit f = fit_stz(*d);
    const int n = f.pivot_free_parameters;
    EXPECT_EQ(n, f.at_boundary() ? 2 : 3);
    EXPECT_GT(max_abs_correlation(f.cov_inv_zeta, n), 0.97);
    EXPECT_LT(max_abs_correlation(f.pivot_cov, n), 0.5);
    EXPECT_NEAR(f.pivot_params[2], f.p.kappa, 1e-14);
    EXPECT_NEAR(f.pivot_err[2], f.err[1], 1e-9 * f.err[1]);
    EXPECT_NEAR(f.pivot_params[0], std::log(stz_rate(f.p, f.pivots.s1)), 1e-12);
    EXPECT_NEAR(f.pivot_params[1], std::log(stz_rate(f.p, f.pivots.s2)), 1e-12);
    const Mat3 T = StzParametrisation{f.pivots, true, 0.0}.raw_jacobian({f.p.A, f.p.kappa, f.inv_zeta});
    const Mat3 back = transform_covariance(T, f.pivot_cov);
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(back[i][i], f.cov_inv_zeta[i][i], 1e-6 * f.cov_inv_zeta[i][i]);
    EXPECT_NEAR(f.pivot_corr[0][1], f.pivot_cov[0][1] / (f.pivot_err[0] * f.pivot_err[1]), 1e-12);
  }
  EXPECT_GT(max_abs_correlation(fit_stz(straight).cov_inv_zeta, 3), 0.999);
}

// Each finite end of every interval lies on its profile, delta above the
// minimum, and is the first crossing: halfway from the best value the
// profile has risen by less. The wider interval contains the narrower.
TEST(Stz, ProfileIntervalEndsLieOnTheProfile) {
  for (const StzData& d : {synthetic({1.5, 6.0, 10.0}, 101, 0.006, 0.01), paper_mu04_points()}) {
    const StzFit f = fit_stz(d);
    const StzHeldChi2 S(d, f.sigma_eff_free);
    const double s_best = f.s_star;
    const double theta_best = std::atan(s_best);
    for (const StzProfileIntervals* iv : {&f.interval68, &f.interval95}) {
      const auto check = [&](StzProfiled which, const StzInterval& i, double best, const char* name) {
        for (const auto& [v, end] : {std::pair{i.lo, i.lo_end}, std::pair{i.hi, i.hi_end}}) {
          if (end != StzIntervalEnd::crossing) continue;
          EXPECT_NEAR(S.at(which, v).chi2 - f.profile_chi2_min, iv->delta_chi2, 1e-6) << name << " at " << v;
          const double rise = S.at(which, (v + best) / 2).chi2 - f.profile_chi2_min;
          EXPECT_GE(rise, -1e-9) << name;
          EXPECT_LT(rise, iv->delta_chi2) << name;
        }
        EXPECT_TRUE(inside(i, best)) << name;
      };
      check(StzProfiled::A, iv->A, f.p.A, "A");
      check(StzProfiled::kappa, iv->kappa, f.p.kappa, "kappa");
      check(StzProfiled::inv_zeta, iv->inv_zeta, f.inv_zeta, "1/zeta");
      const StzInterval s_star{std::tan(iv->theta_star.lo), std::tan(iv->theta_star.hi), iv->theta_star.lo_end,
                               iv->theta_star.hi_end};
      check(StzProfiled::s_star, s_star, s_best, "s*");
      EXPECT_TRUE(inside(iv->theta_star, theta_best));
      EXPECT_TRUE(inside(iv->zeta, f.p.zeta));
    }
    EXPECT_LE(f.interval95.A.lo, f.interval68.A.lo);
    EXPECT_GE(f.interval95.A.hi, f.interval68.A.hi);
    EXPECT_LE(f.interval95.zeta.lo, f.interval68.zeta.lo);
    // The one-sided 95% limit (2.71) lies between the 68% (1) and 95% (3.84) upper ends.
    EXPECT_GT(f.inv_zeta_upper95, f.interval68.inv_zeta.hi);
    EXPECT_LT(f.inv_zeta_upper95, f.interval95.inv_zeta.hi);
  }
}

// Where chi2 is quadratic in the parameters over their errors (noiseless
// points, errors of 1e-4 of the rate), the profile interval is the
// delta-method one, best +- 1 (or 1.96) standard errors, for A, kappa,
// zeta and theta* alike.
TEST(Stz, ProfileIntervalOfANearlyLinearProblemIsTheDeltaMethodOne) {
  const StzParams truth{1.5, 6.0, 10.0};
  StzData d = synthetic(truth, 7, 1e-5, 1e-4, 1e-5);
  for (std::size_t k = 0; k < d.s.size(); ++k) {
    d.s[k] = 0.17 + 0.025 * static_cast<double>(k);
    d.y[k] = stz_rate(truth, d.s[k]);
  }
  const StzFit f = fit_stz(d);
  const auto check = [](const StzInterval& i, double best, double err, double z, const char* name) {
    EXPECT_NEAR(i.lo, best - z * err, 0.02 * err) << name;
    EXPECT_NEAR(i.hi, best + z * err, 0.02 * err) << name;
    EXPECT_EQ(i.lo_end, StzIntervalEnd::crossing) << name;
    EXPECT_EQ(i.hi_end, StzIntervalEnd::crossing) << name;
  };
  for (const auto& [iv, z] : {std::pair{&f.interval68, 1.0}, std::pair{&f.interval95, 1.959964}}) {
    check(iv->A, f.p.A, f.err[0], z, "A");
    check(iv->kappa, f.p.kappa, f.err[1], z, "kappa");
    check(iv->zeta, f.p.zeta, f.err[2], z, "zeta");
    check(iv->theta_star, f.theta_star, f.theta_star_err, z, "theta*");
  }
}

// Coverage: over 200 synthetic data sets from known (A, kappa, zeta), the
// 68.3% intervals hold the truth in 137 +- 7 of them and the 95% ones in
// 190 +- 3 (binomial); the bounds are 3 of those standard deviations.
TEST(Stz, ProfileIntervalsCoverTheTruth) {
  const StzParams truth{1.5, 6.0, 10.0};
  const double theta = stz_repose_angle(truth);
  const int sets = 200;
  int in68[4] = {0, 0, 0, 0}, in95[4] = {0, 0, 0, 0};
  for (int seed = 1; seed <= sets; ++seed) {
    const StzFit f = fit_stz(synthetic(truth, 1000 + seed, 0.002, 0.02));
    for (const auto& [iv, count] : {std::pair{&f.interval68, in68}, std::pair{&f.interval95, in95}}) {
      count[0] += inside(iv->A, truth.A);
      count[1] += inside(iv->kappa, truth.kappa);
      count[2] += inside(iv->zeta, truth.zeta);
      count[3] += inside(iv->theta_star, theta);
    }
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_GE(in68[i], 117) << "parameter " << i;
    EXPECT_LE(in68[i], 156) << "parameter " << i;
    EXPECT_GE(in95[i], 181) << "parameter " << i;
    EXPECT_LE(in95[i], 199) << "parameter " << i;
  }
}

// On the boundary (data without a yield stress, best 1/zeta <= 0) the
// intervals are defined from the surface's value at c = 0: 1/zeta's and
// theta*'s lower ends are the boundary 0, zeta's upper end infinity, while
// A and kappa have two crossings.
TEST(Stz, BoundaryFitGivesAnOpenEndedZetaInterval) {
  int boundary = 0;
  for (int seed = 301; seed <= 310; ++seed) {
    const StzFit f = fit_stz(synthetic({1.5, 6.0, kInf}, seed, 0.006, 0.01));
    if (!f.at_boundary()) continue;
    ++boundary;
    const StzHeldChi2 S(synthetic({1.5, 6.0, kInf}, seed, 0.006, 0.01), f.sigma_eff_free);
    EXPECT_NEAR(f.profile_chi2_min, S.at(StzProfiled::inv_zeta, 0.0).chi2, 1e-9);
    for (const StzProfileIntervals* iv : {&f.interval68, &f.interval95}) {
      EXPECT_EQ(iv->inv_zeta.lo, 0.0);
      EXPECT_EQ(iv->inv_zeta.lo_end, StzIntervalEnd::boundary);
      EXPECT_EQ(iv->inv_zeta.hi_end, StzIntervalEnd::crossing);
      EXPECT_TRUE(std::isinf(iv->zeta.hi) && iv->zeta.hi > 0);
      EXPECT_EQ(iv->zeta.hi_end, StzIntervalEnd::boundary);
      EXPECT_NEAR(iv->zeta.lo, 1.0 / iv->inv_zeta.hi, 1e-12 * iv->zeta.lo);
      EXPECT_EQ(iv->theta_star.lo, 0.0);
      EXPECT_EQ(iv->theta_star.lo_end, StzIntervalEnd::boundary);
      EXPECT_GT(iv->theta_star.hi, 0.0);
      for (const StzInterval* i : {&iv->A, &iv->kappa}) {
        EXPECT_EQ(i->lo_end, StzIntervalEnd::crossing);
        EXPECT_EQ(i->hi_end, StzIntervalEnd::crossing);
      }
      EXPECT_TRUE(inside(iv->A, f.p.A));
    }
    EXPECT_GT(f.interval95.inv_zeta.hi, f.inv_zeta_upper95);
  }
  EXPECT_GE(boundary, 3);
}

// The straight branch (paper preset, mu = 0.4): along kappa -> 0, A -> infinity
// the curve tends to a s - b/s, which the points allow, so A has no upper
// crossing, kappa no lower one and zeta no upper one (c -> 0+ there, while c = 0
// itself, A sinh(kappa s), is excluded: end open, not boundary). The yield
// s* stays finite along it: theta* is bounded on both sides.
TEST(Stz, StraightBranchLeavesAAndKappaOpen) {
  const StzFit f = fit_stz(paper_mu04_points());
  for (const StzProfileIntervals* iv : {&f.interval68, &f.interval95}) {
    EXPECT_EQ(iv->A.hi_end, StzIntervalEnd::open);
    EXPECT_TRUE(std::isinf(iv->A.hi));
    EXPECT_EQ(iv->A.lo_end, StzIntervalEnd::crossing);
    EXPECT_EQ(iv->kappa.lo_end, StzIntervalEnd::open);
    EXPECT_EQ(iv->kappa.lo, 0.0);
    EXPECT_EQ(iv->zeta.hi_end, StzIntervalEnd::open);
    EXPECT_TRUE(std::isinf(iv->zeta.hi));
    EXPECT_EQ(iv->inv_zeta.lo_end, StzIntervalEnd::open);
    EXPECT_EQ(iv->theta_star.lo_end, StzIntervalEnd::crossing);
    EXPECT_EQ(iv->theta_star.hi_end, StzIntervalEnd::crossing);
    EXPECT_GT(iv->theta_star.lo, 8.5 * std::numbers::pi / 180);
    EXPECT_LT(iv->theta_star.hi, 11.0 * std::numbers::pi / 180);
  }
}
