// Slab profiles by hand (measure/profiles.hpp): exact circle-strip areas,
// the packing fraction of a hand-placed configuration, the sharing of a
// contact's l (x) f among the slabs its branch vector crosses, the weight
// above, the temperature about the local mean line; and the plateau test of
// the incline run on synthetic series.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "run/incline_point.hpp"
#include "contact/contact_set.hpp"
#include "core/grains.hpp"
#include "core/material.hpp"
#include "core/rng.hpp"
#include "measure/profiles.hpp"

namespace {

using cdrheo::ContactSet;
using cdrheo::Grains;
using cdrheo::measure::ProfileSums;
using cdrheo::measure::SlabGrid;
constexpr double pi = std::numbers::pi;

Grains disks(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r) {
  Grains g;
  g.resize(x.size());
  g.x = x;
  g.y = y;
  g.r = r;
  cdrheo::set_mass_and_inertia(g);
  return g;
}

SlabGrid grid(double y0, double h, int n) {
  SlabGrid G;
  G.y0 = y0;
  G.h = h;
  G.n = n;
  return G;
}

}  // namespace

TEST(SlabArea, CircularSegments) {
  using cdrheo::measure::disk_area_below;
  using cdrheo::measure::disk_area_between;
  const double r = 0.8;
  EXPECT_DOUBLE_EQ(disk_area_below(1.0, r, 1.0), pi * r * r / 2);  // through the centre
  EXPECT_DOUBLE_EQ(disk_area_below(1.0, r, 5.0), pi * r * r);
  EXPECT_EQ(disk_area_below(1.0, r, -5.0), 0.0);
  // Cap of height r/2 (chord r/2 from the centre): r^2 (pi/3 - sqrt(3)/4).
  const double cap = r * r * (pi / 3 - std::sqrt(3.0) / 4);
  EXPECT_NEAR(disk_area_below(0.0, r, -r / 2), cap, 1e-15);
  EXPECT_NEAR(disk_area_between(0.0, r, r / 2, 10.0), cap, 1e-15);
  // The band |y| < r/2 is the rest.
  EXPECT_NEAR(disk_area_between(0.0, r, -r / 2, r / 2), pi * r * r - 2 * cap, 1e-14);
  EXPECT_EQ(disk_area_between(0.0, r, 2.0, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(disk_area_between(0.0, r, -1.0, 1.0), pi * r * r);
}

// Three disks and two slabs [0, 1), [1, 2) in a strip of width 4:
//  A r = 0.5 at y = 0.5: wholly in slab 0;  B r = 0.6 at y = 1: half in each;
//  C r = 0.8 at y = 1.4 (fixed): cap below y = 1 of height 0.4 = r/2 in slab 0,
//  the rest (up to 2.2) clipped at y = 2: cap above 2 of height 0.2 left out.
TEST(SlabArea, PackingFractionOfAHandPlacedConfiguration) {
  Grains g = disks({1.0, 2.0, 3.0}, {0.5, 1.0, 1.4}, {0.5, 0.6, 0.8});
  g.inv_m[2] = g.inv_I[2] = 0.0;  // fixed grains are material too
  ProfileSums S(grid(0.0, 1.0, 2), 4.0);
  cdrheo::measure::accumulate_profiles(S, g, ContactSet{}, 1.0, false);
  const auto P = cdrheo::measure::compute_profiles(S);
  const double capC = 0.64 * (pi / 3 - std::sqrt(3.0) / 4);  // height r/2 = 0.4
  // Cap of height 0.2 = r/4 above y = 2: r^2 acos(3/4) - (3r/4) sqrt(r^2 - 9r^2/16).
  const double topC = 0.64 * std::acos(0.75) - 0.6 * std::sqrt(0.64 - 0.36);
  const double slab0 = pi * 0.25 + pi * 0.36 / 2 + capC;
  const double slab1 = pi * 0.36 / 2 + (pi * 0.64 - capC - topC);
  EXPECT_NEAR(P.nu[0], slab0 / 4.0, 1e-14);
  EXPECT_NEAR(P.nu[1], slab1 / 4.0, 1e-14);
  // Velocities: only mobile centres count (A in slab 0, B at y = 1 in slab 1).
  EXPECT_EQ(P.count[0], 1.0);
  EXPECT_EQ(P.count[1], 1.0);
  // Weight above planes, averaged over the slab: A is at mid slab 0 (half of
  // it), B at the bottom of slab 1 (all of slab 0, none of slab 1); C is fixed.
  EXPECT_NEAR(P.M[0], (0.5 * g.m[0] + g.m[1]) / 4.0, 1e-15);
  EXPECT_NEAR(P.M[1], 0.0, 1e-15);
}

// One contact from i at y = 0.5 to j at y = 2.5, slabs of height 1: the
// branch vector spends 1/4, 1/2, 1/4 of its length in slabs 0, 1, 2, and
// none in slab 3. Normal impulse only: l (x) P / dt = |l| P_n n (x) n / dt.
TEST(SlabStress, ContactSharedByBranchLength) {
  Grains g = disks({1.0, 1.0 + 2.0 * std::tan(0.3)}, {0.5, 2.5}, {1.0, 1.2});
  ContactSet c;
  c.resize(1);
  c.i[0] = 0;
  c.j[0] = 1;
  const double dx = g.x[1] - g.x[0], dy = 2.0, d = std::hypot(dx, dy);
  c.nx[0] = dx / d;
  c.ny[0] = dy / d;
  c.dist[0] = d;
  c.dy[0] = dy;
  c.pn[0] = 0.3;
  c.pt[0] = 0.1;  // ignored on the frictionless path
  const double dt = 0.5, Lx = 10.0;
  ProfileSums S(grid(0.0, 1.0, 4), Lx);
  g.vx.assign(2, 0.0);
  g.vy.assign(2, 0.0);
  cdrheo::measure::accumulate_profiles(S, g, c, dt, false);
  const auto P = cdrheo::measure::compute_profiles(S);
  const double f = 0.3 / dt * d / (Lx * 1.0);  // |l| |f| / slab area
  const double share[4] = {0.25, 0.5, 0.25, 0.0};
  for (int s = 0; s < 4; ++s) {
    EXPECT_NEAR(P.syy[s], share[s] * f * c.ny[0] * c.ny[0], 1e-14) << s;
    EXPECT_NEAR(P.sxx[s], share[s] * f * c.nx[0] * c.nx[0], 1e-14) << s;
    EXPECT_NEAR(P.sxy[s], share[s] * f * c.nx[0] * c.ny[0], 1e-14) << s;
    EXPECT_NEAR(P.sigma[s], -share[s] * f * c.nx[0] * c.ny[0], 1e-14) << s;
  }
  // With friction the tangential impulse adds l (x) P_t t, t = (-ny, nx).
  ProfileSums F(grid(0.0, 1.0, 4), Lx);
  cdrheo::measure::accumulate_profiles(F, g, c, dt, true);
  const auto Q = cdrheo::measure::compute_profiles(F);
  const double ft = 0.1 / dt * d / Lx;
  EXPECT_NEAR(Q.sxy[1], 0.5 * (f * c.nx[0] * c.ny[0] + ft * c.nx[0] * c.nx[0]), 1e-14);
  EXPECT_NEAR(Q.syx[1], 0.5 * (f * c.ny[0] * c.nx[0] - ft * c.ny[0] * c.ny[0]), 1e-14);
}

// Grains whose velocity is exactly linear in y have no temperature: the
// local mean is the fitted line, not the slab average (which would leave
// (gd h)^2 / 12 for a uniform spread). A random part on top comes back.
TEST(SlabTemperature, LocalMeanLineRemovesTheGradient) {
  cdrheo::Rng rng(9);
  const int n = 4000;
  std::vector<double> x(n), y(n), r(n, 0.5);
  for (int k = 0; k < n; ++k) {
    x[k] = rng.uniform(0.0, 100.0);
    y[k] = rng.uniform(0.0, 1.0);
  }
  Grains g = disks(x, y, r);
  const double gd = 2.0;
  for (int k = 0; k < n; ++k) {
    g.vx[k] = 3.0 + gd * g.y[k];
    g.vy[k] = 0.0;
  }
  ProfileSums S(grid(0.0, 1.0, 1), 100.0);
  cdrheo::measure::accumulate_profiles(S, g, ContactSet{}, 1.0, false);
  auto P = cdrheo::measure::compute_profiles(S);
  EXPECT_NEAR(P.T[0], 0.0, 1e-12);
  EXPECT_NEAR(P.ux[0], 3.0 + gd * 0.5, 1e-12);  // the line at the slab centre
  EXPECT_NEAR(P.sxx_kin[0], 0.0, 1e-10);
  // Add +-a to vx and +-b to vy (random signs): T = a^2 + b^2 up to sampling.
  const double a = 0.3, b = 0.2;
  for (int k = 0; k < n; ++k) {
    g.vx[k] += rng.uniform() < 0.5 ? -a : a;
    g.vy[k] = rng.uniform() < 0.5 ? -b : b;
  }
  ProfileSums S2(grid(0.0, 1.0, 1), 100.0);
  cdrheo::measure::accumulate_profiles(S2, g, ContactSet{}, 1.0, false);
  P = cdrheo::measure::compute_profiles(S2);
  EXPECT_NEAR(P.T[0], a * a + b * b, 0.01 * (a * a + b * b));
}

TEST(PlateauDetector, SteadyRampAndSlowApproach) {
  using cdrheo::app::PlateauDetector;
  cdrheo::Rng rng(1);
  PlateauDetector flat, ramp, approach;
  for (int k = 1; k <= 400; ++k) {
    const double t = 0.5 * k, noise = 0.02 * (rng.uniform() - 0.5);
    flat.add(t, 50.0 * (1 + noise), 7.0 * (1 + 2 * noise));
    ramp.add(t, 0.2 * t * (1 + noise), 0.01 * t * t);
    approach.add(t, 50.0 * (1 - std::exp(-t / 150.0)), 7.0 * std::pow(1 - std::exp(-t / 150.0), 2));
  }
  EXPECT_TRUE(flat.check(0.05).steady);
  const auto v = ramp.check(0.05);
  EXPECT_FALSE(v.steady);
  EXPECT_NEAR(v.q_change, 2.0 / 7.0, 0.01);  // means 5t/8 and 7t/8 of a linear ramp
  // At t = 200 an approach with time constant 150 is still 26% short of the
  // plateau: the growing quarter windows see it move.
  EXPECT_FALSE(approach.check(0.05).steady);
}

// The gate on the halves of the averaging window: a noisy steady flow
// passes, a flow that speeds up by half while it is averaged (the paper
// preset's 8 deg mu = 0 run rose by 36%) fails, and the margin is
// se_factor standard errors where the noise dominates.
TEST(PlateauDetector, DriftGateCatchesAFlowThatSpeedsUpWhileAveraged) {
  using cdrheo::app::PlateauDetector;
  cdrheo::Rng rng(3);
  PlateauDetector noisy, speeding;
  for (int k = 0; k <= 800; ++k) {
    const double t = 20 + 0.5 * k, noise = 0.4 * (rng.uniform() - 0.5);
    noisy.add(t, 30.0 * (1 + noise), 0.2 * (1 + 2 * noise));
    const double q = 25.0 + 25.0 * (t - 20) / 400;  // 25 -> 50 over the window
    speeding.add(t, q * (1 + noise), 0.2 * std::pow(q / 25.0, 2) * (1 + 2 * noise));
  }
  EXPECT_TRUE(noisy.hold(20, 220, 420.25, 0.05).steady);
  const auto v = speeding.hold(20, 220, 420.25, 0.05);
  EXPECT_FALSE(v.steady);
  EXPECT_GE(v.q_allowed, PlateauDetector::kDriftTolFactor * 0.05);  // the looser tolerance applies
  // and the looser SE factor: hold() is compare() with both factors.
  const auto same = speeding.compare(20, 220, 420.25, PlateauDetector::kDriftTolFactor * 0.05,
                                     PlateauDetector::kDriftSeFactor);
  EXPECT_EQ(v.q_allowed, same.q_allowed);
  EXPECT_EQ(v.ke_allowed, same.ke_allowed);
  EXPECT_NEAR(v.q_change, (43.75 - 31.25) / 43.75, 0.03);  // halves' means of the ramp
  // Where the standard errors set the margin, it scales with se_factor.
  const auto two = noisy.compare(20, 220, 420.25, 0.0, 2.0), three = noisy.compare(20, 220, 420.25, 0.0, 3.0);
  EXPECT_GT(two.q_allowed, 0.0);
  EXPECT_NEAR(three.q_allowed, 1.5 * two.q_allowed, 1e-12);
}

// The early accelerating verdict: a constant acceleration (a ramp of Q, 2/7
// between the quarters at every t, up to the noise) is called 10% of t after
// t_max/4, not before; an approach to a plateau, Q ~ 1 - exp(-t/tau), with
// noise, is called only if the plateau test alone would not find it by
// t_max either (tau comparable to t_max: the verdict is the same, sooner);
// a flow that slows down is never called.
TEST(PlateauDetector, AcceleratingOnlyWhenTheGrowthDoesNotSlow) {
  using cdrheo::app::AccelerationWatch;
  using cdrheo::app::PlateauDetector;
  const double t_max = 400, tol = 0.05;
  cdrheo::Rng rng(2);
  PlateauDetector ramp, decel;
  AccelerationWatch ramp_w, decel_w;
  const std::vector<double> taus = {10, 20, 40, 60, 80, 100, 150, 200, 400};
  std::vector<PlateauDetector> approach(taus.size());
  std::vector<AccelerationWatch> approach_w(taus.size());
  std::vector<char> called(taus.size(), 0), found(taus.size(), 0);
  bool decel_called = false;
  double ramp_first_call = -1;
  for (int k = 1; k <= 800; ++k) {
    const double t = 0.5 * k, noise = 0.01 * (rng.uniform() - 0.5);
    ramp.add(t, 0.2 * t * (1 + noise), 0.01 * t * t);
    decel.add(t, 50.0 * (1 + std::exp(-t / 100.0)) * (1 + noise), 7.0);
    for (std::size_t j = 0; j < taus.size(); ++j) {
      const double q = 50.0 * (1 - std::exp(-t / taus[j])) * (1 + noise);
      approach[j].add(t, q, 7.0 * q * q / 2500.0);
      const auto now = approach[j].check(tol);
      if (t >= 20 && now.steady) found[j] = 1;
      if (!found[j] && approach_w[j].update(approach[j], now, t_max, tol)) called[j] = 1;
    }
    if (ramp_w.update(ramp, ramp.check(tol), t_max, tol) && ramp_first_call < 0) {
      ramp_first_call = t;
      EXPECT_NEAR(ramp_w.half().q_change, 2.0 / 7.0, 0.01);  // the test at t/2, reported
    }
    decel_called = decel_called || decel_w.update(decel, decel.check(tol), t_max, tol);
  }
  EXPECT_GE(ramp_first_call, 1.1 * t_max / 4);
  EXPECT_LE(ramp_first_call, 1.1 * t_max / 4 + 1);
  for (std::size_t j = 0; j < taus.size(); ++j) {
    if (called[j]) {
      EXPECT_FALSE(found[j]) << "tau " << taus[j];
    }
    if (taus[j] <= 60) {
      EXPECT_TRUE(found[j]) << "tau " << taus[j];  // the test has plateaus to protect
    }
  }
  EXPECT_FALSE(decel_called);
}
