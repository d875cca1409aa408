// Anderson mixing (contact/anderson.hpp) and the NLGS that uses it: on a
// linear contraction it finds the fixed point in a few steps where the
// plain iteration needs hundreds; in the contact solver it converges to the
// impulses plain NLGS converges to, in fewer sweeps on a dense step (its
// thread determinism is tested with the parallel solver's).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "contact/anderson.hpp"
#include "scene/packing.hpp"
#include "scene/simple_shear.hpp"

using namespace cdrheo;

namespace {

// x <- M x + b with M = 0.5 I + 0.47 S (S the cyclic shift): spectral radius
// 0.97, so the plain iteration contracts by only 3% per step.
struct LinearMap {
  int n = 6;
  std::vector<double> M, b;
  LinearMap() : M(n * n, 0.0), b(n) {
    for (int i = 0; i < n; ++i) {
      M[i * n + i] = 0.5;
      M[i * n + (i + 1) % n] = 0.47;
      b[i] = 1.0 + i;
    }
  }
  std::vector<double> apply(const std::vector<double>& x) const {
    std::vector<double> y(b);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) y[i] += M[i * n + j] * x[j];
    return y;
  }
  double residual(const std::vector<double>& x) const {
    const auto y = apply(x);
    double s = 0;
    for (int i = 0; i < n; ++i) s += (y[i] - x[i]) * (y[i] - x[i]);
    return std::sqrt(s);
  }
};

int iterations_to(const LinearMap& m, int depth, double tol) {
  AndersonMixer mixer(depth);
  std::vector<double> x(m.n, 0.0), f(m.n);
  for (int it = 1; it <= 100000; ++it) {
    std::vector<double> g = m.apply(x);
    for (int i = 0; i < m.n; ++i) f[i] = g[i] - x[i];
    if (depth > 0) mixer.push(g, f, true);
    x = g;
    if (m.residual(x) < tol) return it;
  }
  return -1;
}

}  // namespace

TEST(Anderson, FindsTheFixedPointOfALinearContractionInFewSteps) {
  const LinearMap m;
  const int plain = iterations_to(m, 0, 1e-10);
  const int mixed = iterations_to(m, 6, 1e-10);
  // Depth n on an n-dimensional linear map is GMRES in disguise: exact after
  // n + 1 steps up to round-off.
  EXPECT_GT(plain, 300);
  ASSERT_GT(mixed, 0);
  EXPECT_LE(mixed, 10);
}

TEST(Anderson, ClearForgetsTheHistory) {
  const LinearMap m;
  AndersonMixer mixer(3);
  std::vector<double> x(m.n, 0.0), f(m.n);
  for (int it = 0; it < 4; ++it) {
    std::vector<double> g = m.apply(x);
    for (int i = 0; i < m.n; ++i) f[i] = g[i] - x[i];
    mixer.push(g, f, true);
    x = g;
  }
  mixer.clear();
  // The first push after a clear has no difference to mix with: g unchanged.
  std::vector<double> g = m.apply(x), g0 = g;
  for (int i = 0; i < m.n; ++i) f[i] = g[i] - x[i];
  mixer.push(g, f, true);
  EXPECT_EQ(g, g0);
}

// One step of a dense frictionless and a frictional shear state, solved to
// 1e-10 with and without mixing: the same impulses, fewer sweeps mixed.
class MixedSolve : public testing::TestWithParam<double> {};

TEST_P(MixedSolve, SameImpulsesInFewerSweeps) {
  const double mu = GetParam();
  Packing pk = make_packing(400, mu > 0 ? 0.79 : 0.82, Material{}, 3);
  ShearParams p;
  p.mu = mu;
  p.tol = 1e-3;
  SimpleShear warm(p, pk.grains, pk.cell);
  while (warm.strain() < 0.5) warm.step();
  const ShearState st = warm.save_state();
  p.tol = 1e-10;
  p.max_sweeps = 200000;
  SimpleShear plain(p, warm.grains(), warm.cell());
  p.anderson = 5;
  SimpleShear mixed(p, warm.grains(), warm.cell());
  plain.load_state(st);
  mixed.load_state(st);
  plain.step();
  mixed.step();
  ASSERT_TRUE(plain.last().converged);
  ASSERT_TRUE(mixed.last().converged);
  const ContactSet &a = plain.contacts(), &b = mixed.contacts();
  ASSERT_EQ(a.size(), b.size());
  double diff = 0, norm = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    diff += std::abs(a.pn[k] - b.pn[k]) + std::abs(a.pt[k] - b.pt[k]);
    norm += a.pn[k] + std::abs(a.pt[k]);
    EXPECT_GE(b.pn[k], 0.0);
    EXPECT_LE(std::abs(b.pt[k]), mu * b.pn[k] * (1 + 1e-12));
  }
  EXPECT_LT(diff / norm, 1e-6);
  // Measured: 1.7x fewer with friction, more without (bench/nlgs_bench).
  EXPECT_LT(3 * mixed.last().sweeps, 2 * plain.last().sweeps)
      << "plain " << plain.last().sweeps << " sweeps, mixed " << mixed.last().sweeps;
}

INSTANTIATE_TEST_SUITE_P(Frictions, MixedSolve, testing::Values(0.0, 0.4));
