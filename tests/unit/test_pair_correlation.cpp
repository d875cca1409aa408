// Pair correlation g(d), d = |r_ij| / (R_i + R_j) (measure/pair_correlation.hpp):
// bin placement and normalisation by hand, a square lattice, an ideal gas,
// and pairs across the Lees-Edwards boundary.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "core/grains.hpp"
#include "core/lees_edwards.hpp"
#include "core/material.hpp"
#include "core/rng.hpp"
#include "measure/pair_correlation.hpp"

namespace {

using cdrheo::Grains;
using cdrheo::LeesEdwardsCell;
using cdrheo::measure::PairCorrelation;

LeesEdwardsCell cell_with_offset(double L, double off) {
  LeesEdwardsCell c(L);
  c.set_offset(off);
  return c;
}

Grains grains_at(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r) {
  Grains g;
  g.resize(r.size());
  g.x = x;
  g.y = y;
  g.r = r;
  cdrheo::set_mass_and_inertia(g);
  return g;
}

double total(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

}  // namespace

// Three disks, R = 0.5, 0.7, 0.6 (pair sums 1.2, 1.1, 1.3), L = 40, A = 1600,
// away from every boundary, with a non-zero offset that must not matter:
//   A at (x0, y0), B at (x0 + 1.2 * 1.005, y0), C at (x0, y0 + 1.1 * 2.505)
//   d_AB = 1.005 -> bin 100, d_AC = 2.505 -> bin 250,
//   d_BC = sqrt(1.206^2 + 2.7555^2) / 1.3 = 3.00786 / 1.3 = 2.3137 -> bin 231.
// Ideal gas: S = sum_{i<j} (R_i + R_j)^2 = 1.44 + 1.21 + 1.69 = 4.34
// (= (N - 2) sum R^2 + (sum R)^2 = 1.10 + 3.24), so bin k expects
// E_k = pi S h^2 (2k + 1) / A, e.g. E_100 = pi * 4.34 * 1e-4 * 201 / 1600
// = 1.71284e-4, g_100 = 1 / E_100 = 5838.2.
TEST(PairCorrelation, HandPlacedDisksLandInTheirBinsWithIdealGasNormalisation) {
  const double x0 = -3.1, y0 = 2.2;
  const Grains g = grains_at({x0, x0 + 1.2 * 1.005, x0}, {y0, y0, y0 + 1.1 * 2.505}, {0.5, 0.7, 0.6});
  PairCorrelation pc(5.0, 0.01);
  ASSERT_EQ(pc.bins(), 500u);
  pc.add(g, cell_with_offset(40.0, 13.7));
  EXPECT_EQ(pc.configurations(), 1u);
  EXPECT_DOUBLE_EQ(total(pc.counts()), 3.0);
  EXPECT_EQ(pc.counts()[100], 1.0);
  EXPECT_EQ(pc.counts()[250], 1.0);
  EXPECT_EQ(pc.counts()[231], 1.0);

  const double S = 4.34, A = 1600.0, h = 0.01;
  const auto gv = pc.g();
  const auto d = pc.d();
  EXPECT_NEAR(d[100], 1.005, 1e-12);
  EXPECT_NEAR(d[231], 2.315, 1e-12);
  for (std::size_t k : {100u, 231u, 250u}) {
    const double E = std::numbers::pi * S * h * h * (2.0 * k + 1.0) / A;
    EXPECT_NEAR(pc.expected()[k], E, 1e-15 * E) << "bin " << k;
    EXPECT_NEAR(gv[k], 1.0 / E, 1e-9 / E) << "bin " << k;
  }
  EXPECT_NEAR(gv[100], 5838.2, 0.1);
  EXPECT_EQ(gv[99], 0.0);
  EXPECT_EQ(gv[101], 0.0);

  // A second, identical configuration doubles counts and expectation: g unchanged.
  pc.add(g, cell_with_offset(40.0, 0.0));
  EXPECT_EQ(pc.configurations(), 2u);
  EXPECT_EQ(pc.counts()[100], 2.0);
  EXPECT_NEAR(pc.g()[100], gv[100], 1e-9 * gv[100]);
}

// Square lattice, a = 1, R = a/2 (so d = |r| / a), 12 x 12 in L = 12, with
// an offset of 3 a that keeps the lattice continuous across the boundary.
// Every disk has 4 neighbours at d = 1, 4 at sqrt(2), 4 at 2, 8 at sqrt(5).
TEST(PairCorrelation, SquareLatticePeaksAtOneAndSqrtTwo) {
  const int M = 12;
  const double a = 1.0, L = M * a;
  std::vector<double> x, y, r;
  for (int i = 0; i < M; ++i)
    for (int j = 0; j < M; ++j) {
      x.push_back(-L / 2 + (i + 0.5) * a);
      y.push_back(-L / 2 + (j + 0.5) * a);
      r.push_back(a / 2);
    }
  const double N = static_cast<double>(x.size());
  PairCorrelation pc(5.0, 0.01);
  pc.add(grains_at(x, y, r), cell_with_offset(L, 3 * a));
  const auto& c = pc.counts();

  // Nothing closer than contact; the first occupied bin is d = 1 (bin 100).
  std::size_t first = 0;
  while (first < c.size() && c[first] == 0) ++first;
  EXPECT_EQ(first, 100u);
  EXPECT_EQ(c[100] * 2 / N, 4.0);  // 4 nearest neighbours per disk
  // The next occupied bin is d = sqrt(2) = 1.41421 (bin 141), also 4 per disk.
  std::size_t second = first + 1;
  while (second < c.size() && c[second] == 0) ++second;
  EXPECT_EQ(second, 141u);
  EXPECT_EQ(c[141] * 2 / N, 4.0);
  EXPECT_EQ(c[200] * 2 / N, 4.0);  // d = 2
  EXPECT_EQ(c[223] * 2 / N, 8.0);  // d = sqrt(5) = 2.236
  // All lattice vectors with 0 < |n| < 5 (in units of a), each pair once.
  int shells = 0;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j)
      if (i * i + j * j > 0 && i * i + j * j < 25) ++shells;
  EXPECT_EQ(total(c) * 2 / N, static_cast<double>(shells));
  // The contact bin is the highest peak.
  const auto g = pc.g();
  for (std::size_t k = 0; k < g.size(); ++k) EXPECT_LE(g[k], g[100]) << "bin " << k;
  const auto f = cdrheo::measure::pair_correlation_features(pc);
  EXPECT_NEAR(f.contact_peak_d, 1.005, 1e-12);
  EXPECT_EQ(f.contact_peak, g[100]);
}

// Ideal gas: N = 2000 uniform centres (no exclusion) with the material's
// radii, L from nu = 0.8. In a periodic cell the pair indicators are
// independent even when they share a grain, so each bin's count is binomial,
// variance ~ E_k: the per-bin standard error of g is 1/sqrt(E_k) (E_k = 64 at
// d = 1 to 255 at d = 4). Checks: every bin in [1, 4) within 5 sigma (with
// 300 bins a 5-sigma excursion has probability 2e-4), the sum over [1, 4)
// (E = 4.8e4, sigma = 0.46%) within 4 sigma, and chi^2 over the 300 bins
// within 300 +- 5 sqrt(600).
TEST(PairCorrelation, IdealGasIsOneWithinCountingNoise) {
  const std::size_t N = 2000;
  const cdrheo::Material mat;
  cdrheo::Rng rng(20240607);
  Grains g = cdrheo::make_grains(N, mat, rng);
  const double L = std::sqrt(N * std::numbers::pi * mat.mean_r2() / 0.8);
  for (std::size_t k = 0; k < N; ++k) {
    g.x[k] = rng.uniform(-L / 2, L / 2);
    g.y[k] = rng.uniform(-L / 2, L / 2);
  }
  PairCorrelation pc(5.0, 0.01);
  pc.add(g, cell_with_offset(L, 0.37 * L));
  const auto gv = pc.g();
  const auto& c = pc.counts();
  const auto& e = pc.expected();
  double sum_c = 0, sum_e = 0, chi2 = 0;
  int bins = 0;
  for (std::size_t k = 100; k < 400; ++k) {
    const double sigma = 1.0 / std::sqrt(e[k]);
    EXPECT_LT(std::abs(gv[k] - 1.0), 5 * sigma) << "bin " << k << " g = " << gv[k];
    sum_c += c[k];
    sum_e += e[k];
    chi2 += (c[k] - e[k]) * (c[k] - e[k]) / e[k];
    ++bins;
  }
  ASSERT_EQ(bins, 300);
  EXPECT_GT(e[100], 50.0);
  EXPECT_LT(std::abs(sum_c / sum_e - 1.0), 4.0 / std::sqrt(sum_e));
  EXPECT_LT(std::abs(chi2 - bins), 5 * std::sqrt(2.0 * bins)) << "chi2 = " << chi2;
}

// L = 20, offset 7.3. i at (2.0, 9.6) near the top, j at (-4.7, -9.7) near
// the bottom: j's image above is at (-4.7 + 7.3, -9.7 + 20) = (2.6, 10.3), so
// r_ij = (0.6, 0.7), |r| = sqrt(0.85) = 0.92195; R = 0.45 each, d = 1.02439
// (bin 102). Counted once. Without the offset the nearest image is at
// (-4.7, 10.3), |r| = 6.74, d = 7.5: beyond d_max, not counted.
// Second case needs the x reduction too: i at (-9.8, 9.6), j at (3.5, -9.7):
// image x = 3.5 + 7.3 = 10.8 -> -9.2, r_ij = (0.6, 0.7) again.
TEST(PairCorrelation, PairAcrossLeesEdwardsBoundaryCountedOnceAtTheImageDistance) {
  for (const double xi : {2.0, -9.8}) {
    const double xj = xi == 2.0 ? -4.7 : 3.5;
    const Grains g = grains_at({xi, xj}, {9.6, -9.7}, {0.45, 0.45});
    PairCorrelation pc(5.0, 0.01);
    pc.add(g, cell_with_offset(20.0, 7.3));
    EXPECT_EQ(total(pc.counts()), 1.0) << "xi = " << xi;
    EXPECT_EQ(pc.counts()[102], 1.0) << "xi = " << xi;
    // Same pair in the other order: same single count.
    PairCorrelation swapped(5.0, 0.01);
    swapped.add(grains_at({xj, xi}, {-9.7, 9.6}, {0.45, 0.45}), cell_with_offset(20.0, 7.3));
    EXPECT_EQ(total(swapped.counts()), 1.0);
    EXPECT_EQ(swapped.counts()[102], 1.0);
    PairCorrelation plain(5.0, 0.01);
    plain.add(g, cell_with_offset(20.0, 0.0));
    EXPECT_EQ(total(plain.counts()), 0.0) << "xi = " << xi;
  }
}

// Minimum image is unique only for |r| < L/2: d_max * 2 r_max must be below it.
TEST(PairCorrelation, RefusesACellTooSmallForDMax) {
  const Grains g = grains_at({0.0, 1.0}, {0.0, 0.0}, {0.5, 0.5});
  PairCorrelation pc(5.0, 0.01);
  try {
    pc.add(g, LeesEdwardsCell(10.0));  // 5 * 1 = 5, not below L/2 = 5
    FAIL() << "expected cdrheo::Error";
  } catch (const cdrheo::Error& e) {
    EXPECT_NE(std::string(e.what()).find("L/2"), std::string::npos) << e.what();
  }
  EXPECT_EQ(pc.configurations(), 0u);
  EXPECT_NO_THROW(pc.add(g, LeesEdwardsCell(10.01)));
  EXPECT_THROW(PairCorrelation(5.0, 0.03), cdrheo::Error);  // not a whole number of bins
  EXPECT_THROW(PairCorrelation(-1.0, 0.01), cdrheo::Error);
  EXPECT_THROW(cdrheo::measure::pair_correlation_features(PairCorrelation()), cdrheo::Error);
}
