// Physics of the incline scene (scene/incline.hpp, run/incline_point.hpp) on
// small piles: exact free fall, fixed grains that never move, the exact
// momentum balance of the slab stresses (static and flowing), sigma/p =
// tan(theta) and p = weight above in the bulk of a steady flow, a pile below
// the angle of repose coming to rest, and the statuses of flows that stop or
// keep accelerating.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "run/incline_point.hpp"
#include "base/error.hpp"
#include "core/material.hpp"
#include "measure/profiles.hpp"
#include "scene/incline.hpp"

namespace {

using cdrheo::Grains;
using cdrheo::Incline;
using cdrheo::InclineParams;
using cdrheo::PeriodicStrip;

Grains one_grain(double x, double y, double r) {
  Grains g;
  g.resize(1);
  g.x[0] = x;
  g.y[0] = y;
  g.r[0] = r;
  cdrheo::set_mass_and_inertia(g);
  return g;
}

// A small settled pile (Lx, H in mean diameters).
Incline pile(double Lx_D, double H_D, const InclineParams& p, std::uint64_t seed = 3) {
  cdrheo::PileOptions po;
  po.Lx_D = Lx_D;
  po.H_D = H_D;
  po.settle_dt = 8e-3;
  return cdrheo::make_settled_pile(po, p, cdrheo::Material{}, seed);
}

// Momentum above the planes of each slab, averaged over the slab (the
// quantity whose rate of change closes the slab momentum balance).
void window_momentum(const Incline& s, const cdrheo::measure::SlabGrid& G, std::vector<double>& px,
                     std::vector<double>& py) {
  px.assign(G.n, 0.0);
  py.assign(G.n, 0.0);
  const Grains& g = s.grains();
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (s.fixed(k)) continue;
    for (int b = 0; b < G.n; ++b) {
      const double f = std::clamp((g.y[k] - (G.y0 + b * G.h)) / G.h, 0.0, 1.0);
      px[b] += g.m[k] * g.vx[k] * f / s.strip().Lx();
      py[b] += g.m[k] * g.vy[k] * f / s.strip().Lx();
    }
  }
}

}  // namespace

// Free flight with gravity normal to the base is exact: v_n = -n g dt and
// x_n = x_0 + dt sum v_k = y_0 - g dt^2 n (n + 1) / 2. With dt = 2^-10 and
// g = 1 every number is a dyadic rational: bit-exact.
TEST(InclineFreeFall, ExactToTheScheme) {
  InclineParams p;
  p.dt = std::ldexp(1.0, -10);
  p.theta_deg = 0.0;
  Incline sim(p, one_grain(3.0, 1000.0, 0.7), PeriodicStrip(20.0));
  for (long n = 1; n <= 3000; ++n) {
    sim.step();
    ASSERT_EQ(sim.grains().vy[0], -static_cast<double>(n) * p.dt) << n;
    ASSERT_EQ(sim.grains().y[0], 1000.0 - p.dt * p.dt * static_cast<double>(n * (n + 1)) / 2) << n;
    ASSERT_EQ(sim.grains().x[0], 3.0);
    ASSERT_EQ(sim.grains().vx[0], 0.0);
  }
  EXPECT_DOUBLE_EQ(sim.time(), 3000 * p.dt);
}

// Tilted: the same law along g (sin theta, -cos theta), with x wrapped into
// the strip; the only errors are round-off.
TEST(InclineFreeFall, TiltedAndWrapped) {
  InclineParams p;
  p.dt = 1e-3;
  p.theta_deg = 30.0;
  const double Lx = 7.0;
  Incline sim(p, one_grain(1.0, 50.0, 0.6), PeriodicStrip(Lx));
  const long N = 5000;
  for (long n = 0; n < N; ++n) sim.step();
  const double s = p.dt * p.dt * static_cast<double>(N * (N + 1)) / 2;
  const double gx = std::sin(std::numbers::pi / 6), gy = -std::cos(std::numbers::pi / 6);
  double x = 1.0 + gx * s;
  x -= Lx * std::floor(x / Lx);
  EXPECT_NEAR(sim.grains().x[0], x, 1e-10);
  EXPECT_NEAR(sim.grains().y[0], 50.0 + gy * s, 1e-10);
  EXPECT_NEAR(sim.grains().vx[0], gx * N * p.dt, 1e-12);
  EXPECT_NEAR(sim.grains().vy[0], gy * N * p.dt, 1e-12);
  EXPECT_GT(gx * s, Lx / 2);  // it did cross the periodic boundary
}

// A mobile grain resting on a fixed one under vertical gravity: the contact
// carries the grain's weight, the fixed grain never moves, and the slab
// stress equals the weight above to round-off (static momentum balance).
TEST(InclineStatic, GrainOnAFixedGrainCarriesItsWeight) {
  Grains g;
  g.resize(2);
  g.x = {5.0, 5.0};
  g.y = {0.0, 1.4};
  g.r = {0.7, 0.7};
  cdrheo::set_mass_and_inertia(g);
  g.inv_m[0] = g.inv_I[0] = 0.0;  // the base
  InclineParams p;
  p.dt = 1e-3;
  p.tol = 1e-12;
  Incline sim(p, g, PeriodicStrip(10.0));
  cdrheo::measure::SlabGrid G;
  G.y0 = 0.0;
  G.h = 0.35;
  G.n = 4;
  cdrheo::measure::ProfileSums S(G, 10.0);
  sim.set_observer({.start = {}, .solved = [&](const Incline& s) {
                       cdrheo::measure::accumulate_profiles(S, s.grains(), s.contacts(), s.dt(), false);
                     }});
  for (int k = 0; k < 200; ++k) sim.step();
  EXPECT_EQ(sim.grains().x[0], 5.0);
  EXPECT_EQ(sim.grains().y[0], 0.0);
  EXPECT_NEAR(sim.grains().y[1], 1.4, 1e-12);
  EXPECT_NEAR(sim.contacts().pn[0], g.m[1] * p.dt, 1e-12 * g.m[1] * p.dt);
  const auto P = cdrheo::measure::compute_profiles(S);
  for (int s = 0; s < G.n; ++s) {
    EXPECT_NEAR(P.syy[s], g.m[1] / 10.0, 1e-10) << s;  // weight m g per unit length, every slab below the centre
    EXPECT_NEAR(P.M[s], g.m[1] / 10.0, 1e-10) << s;
    EXPECT_NEAR(P.sigma[s], 0.0, 1e-12) << s;
  }
}

// Fixed grains of a flowing pile keep their positions and zero velocities
// bit for bit.
TEST(InclineFixed, BaseGrainsNeverMove) {
  InclineParams p;
  p.dt = 4e-3;
  p.relax = 1.5;
  Incline sim = pile(10, 6, p);
  sim.set_angle_deg(20.0);
  std::vector<double> x, y;
  for (std::size_t k = 0; k < sim.grains().size(); ++k)
    if (sim.fixed(k)) {
      x.push_back(sim.grains().x[k]);
      y.push_back(sim.grains().y[k]);
    }
  ASSERT_EQ(x.size(), 10u);
  for (int n = 0; n < 2000; ++n) sim.step();
  EXPECT_GT(sim.flow_rate(), 1.0);  // it flows
  std::size_t f = 0;
  for (std::size_t k = 0; k < sim.grains().size(); ++k)
    if (sim.fixed(k)) {
      EXPECT_EQ(sim.grains().x[k], x[f]);
      EXPECT_EQ(sim.grains().y[k], y[f]);
      EXPECT_EQ(sim.grains().vx[k], 0.0);
      EXPECT_EQ(sim.grains().vy[k], 0.0);
      EXPECT_EQ(sim.grains().w[k], 0.0);
      ++f;
    }
}

// The slab momentum balance holds step by step, steady or not. With P the
// momentum above the planes of a slab (averaged over the slab) and M the mass
// above likewise:  dP/dt = g M + Sigma_y.  (the flux through the planes), so
//   Sigma_yy - dP_y/dt = g cos(theta) M,   sigma + dP_x/dt = g sin(theta) M,
// here on a flow still accelerating 10 time units after the tilt. Per step
// the identity is exact if the kinetic flux is counted along each grain's
// path with its full velocity; the stress counts grains by their centres
// with velocities about the local mean (the paper's definition), which
// differs by noise of zero mean: u(y) times the vertical mass flux (x), the
// path-versus-centre counting (y). Measured residuals here: 1e-5 (y),
// 1.4e-3 (x), while dP_x/dt is 20-30% of the driving; tolerances 1e-4 and
// 5e-3. A factor 2 or a sign in the stress, the weight or the momentum
// change would be off by order one.
TEST(InclineBalance, SlabMomentumBalanceClosesInAnyFlow) {
  InclineParams p;
  p.dt = 4e-3;
  p.relax = 1.5;
  Incline sim = pile(10, 8, p);
  sim.set_angle_deg(15.0);
  for (int n = 0; n < 2500; ++n) sim.step();
  cdrheo::measure::SlabGrid G;
  G.y0 = 0.0;
  G.h = 1.4;
  G.n = 7;  // up to 7 <D>, below the surface near 8 <D>
  cdrheo::measure::ProfileSums S(G, sim.strip().Lx());
  sim.set_observer({.start = {}, .solved = [&](const Incline& s) {
                       cdrheo::measure::accumulate_profiles(S, s.grains(), s.contacts(), s.dt(), false);
                     }});
  std::vector<double> px0, py0, px1, py1;
  window_momentum(sim, G, px0, py0);
  const double t0 = sim.time();
  for (int n = 0; n < 5000; ++n) sim.step();
  window_momentum(sim, G, px1, py1);
  const double T = sim.time() - t0;
  const auto P = cdrheo::measure::compute_profiles(S);
  double accel = 0;
  for (int s = 0; s < G.n; ++s) {
    const double pw = -sim.gy() * P.M[s], sw = sim.gx() * P.M[s];
    const double dpy = (py1[s] - py0[s]) / T, dpx = (px1[s] - px0[s]) / T;
    EXPECT_NEAR((P.syy[s] - dpy) / pw, 1.0, 1e-4) << "slab " << s;
    EXPECT_NEAR((P.sigma[s] + dpx) / sw, 1.0, 5e-3) << "slab " << s;
    accel = std::max(accel, dpx / sw);
  }
  EXPECT_GT(accel, 0.02);  // the flow was accelerating: the test saw the dP/dt term
}

// Steady flow at 12 degrees (mu = 0), H = 10 <D>, Lx = 10 <D>, bulk 3 <D>
// from the base and the surface, dt 4e-3, averaged over 80 time units:
//  - Sigma_yy = g cos(theta) M (weight above): within 2% (exact up to the
//    O(dt) kinetic counting and the vertical momentum change, both < 0.5%);
//  - sigma/Sigma_yy = tan(theta) within 6%: -Sigma_xy = g sin(theta) M holds
//    only up to the layer's acceleration, bounded by accel_tol = 3% of the
//    driving, plus noise;
//  - sigma/p = tan(theta) / (1 - N1) likewise, i.e. within 6% + |N1|.
TEST(InclineBalance, SteadyBulkMatchesTheAngleAndTheWeight) {
  cdrheo::app::InclinePoint pt;
  pt.pile.Lx_D = 10;
  pt.pile.H_D = 10;
  pt.incline.theta_deg = 12;
  pt.incline.dt = 4e-3;
  pt.incline.relax = 1.5;
  pt.t_avg = 80;
  pt.t_max = 600;
  pt.block_time = 2;
  pt.bulk_margin_D = 3;
  pt.seed = 2;
  const auto r = cdrheo::app::run_incline_point(pt, "test", true);
  ASSERT_EQ(r.status, cdrheo::app::FlowStatus::steady) << r.message;
  const double tan_t = std::tan(12 * std::numbers::pi / 180);
  const auto& b = r.bulk;
  EXPECT_NEAR(b.at("syy_over_weight").mean, 1.0, 0.02);
  EXPECT_NEAR(b.at("p_over_weight").mean, 1.0, 0.02 + 2 * std::abs(b.at("N1").mean));
  EXPECT_NEAR(b.at("sigma_over_syy").mean / tan_t, 1.0, 0.06);
  EXPECT_NEAR(b.at("sigma_over_p").mean / tan_t, 1.0, 0.06 + std::abs(b.at("N1").mean));
  EXPECT_LE(std::abs(r.accel_fraction), pt.accel_tol);
  // Dense flow: uniform and below jamming, no solver trouble.
  EXPECT_GT(b.at("nu").mean, 0.75);
  EXPECT_LT(b.at("nu").mean, 0.86);
  EXPECT_EQ(r.capped_fraction, 0.0);
  EXPECT_LT(r.max_overlap_over_D, 1e-4);
  EXPECT_GT(r.t_steady, pt.t_min);
}

// Below the angle of repose: a frictional pile (mu = 0.4) at 5 degrees,
// launched down the slope at v_x = 2 sqrt(length g), stops; its kinetic
// energy then falls to the floor set by the solver tolerance (measured:
// KE per grain ~ 1e-23 <m> g <D> at tol 1e-10, ~1e-19 at 1e-8: it scales as
// tol^2, the velocity residual of a converged NLGS step). The same pile
// without friction at 25 degrees keeps flowing.
TEST(InclineRest, PileBelowReposeComesToRest) {
  InclineParams p;
  p.dt = 4e-3;
  p.relax = 1.5;
  p.mu = 0.4;
  p.tol = 1e-10;
  Incline sim = pile(6, 6, p);
  sim.set_angle_deg(5.0);
  for (std::size_t k = 0; k < sim.grains().size(); ++k)
    if (!sim.fixed(k)) sim.grains_mut().vx[k] = 2.0;
  const double unit = 4 * cdrheo::Material{}.mean_r2() * 1.4 * static_cast<double>(sim.n_mobile());
  const double ke0 = sim.kinetic_energy() / unit;
  EXPECT_GT(ke0, 1.0);
  const double t0 = sim.time();
  while (sim.time() - t0 < 20) sim.step();
  const double ke = sim.kinetic_energy() / unit;
  EXPECT_LT(ke, 1e-20) << "still moving: KE per grain " << ke << " <m> g <D>";
  EXPECT_LT(std::abs(sim.flow_rate()), 1e-8);

  InclineParams q = p;
  q.mu = 0.0;
  q.tol = 1e-4;
  Incline slide = pile(6, 6, q);
  slide.set_angle_deg(25.0);
  const double s0 = slide.time();
  while (slide.time() - s0 < 10) slide.step();
  EXPECT_GT(slide.kinetic_energy() / unit, 1.0);
}

namespace {

// A 6 x 6 <D> pile with short windows: runs that end in seconds.
cdrheo::app::InclinePoint small_pile_point() {
  cdrheo::app::InclinePoint pt;
  pt.pile.Lx_D = 6;
  pt.pile.H_D = 6;
  pt.incline.dt = 4e-3;
  pt.incline.relax = 1.5;
  pt.bulk_margin_D = 1;
  pt.t_avg = 20;
  pt.t_min = 5;
  return pt;
}

}  // namespace

// The run reports a stopped pile and a flow that keeps accelerating as such,
// with a message that says so, never as steady.
TEST(InclineStatus, StoppedAndAcceleratingAreReported) {
  cdrheo::app::InclinePoint pt = small_pile_point();
  pt.incline.theta_deg = 5;
  pt.incline.mu = 0.4;
  pt.t_max = 40;
  auto r = cdrheo::app::run_incline_point(pt, "test", true);
  EXPECT_EQ(r.status, cdrheo::app::FlowStatus::stopped) << r.message;
  EXPECT_NE(r.message.find("came to rest"), std::string::npos) << r.message;
  EXPECT_TRUE(r.bulk.empty());
  EXPECT_THROW(cdrheo::app::require_steady(r), cdrheo::Error);

  pt.incline.theta_deg = 40;
  pt.incline.mu = 0.0;
  pt.t_max = 25;
  r = cdrheo::app::run_incline_point(pt, "test", true);
  EXPECT_EQ(r.status, cdrheo::app::FlowStatus::accelerating) << r.message;
  EXPECT_NE(r.message.find("no steady flow"), std::string::npos) << r.message;
  EXPECT_TRUE(r.bulk.empty());
}

// A run started from another run's final state (continuation) takes that
// state as it is: the same pile, the flow where the first run left it, and
// steps and times counted from its own tilt. A run from rest counts only
// the steps after its tilt too (not the deposition's).
TEST(InclineStart, ContinuesFromTheGivenState) {
  cdrheo::app::InclinePoint pt = small_pile_point();
  pt.incline.theta_deg = 40;
  pt.t_max = 10;
  const auto first = cdrheo::app::run_incline_point(pt, "test", true);
  ASSERT_EQ(first.status, cdrheo::app::FlowStatus::accelerating) << first.message;
  EXPECT_EQ(first.steps, std::llround(first.series.t.back() / pt.incline.dt));
  EXPECT_GT(first.pile.settle_steps, 0);

  const cdrheo::app::InclineStart start{first.snapshot, first.pile};
  const auto next = cdrheo::app::run_incline_point(pt, "test", true, &start);
  ASSERT_EQ(next.status, cdrheo::app::FlowStatus::accelerating) << next.message;
  EXPECT_EQ(next.pile.n_mobile, first.pile.n_mobile);
  EXPECT_EQ(next.pile.settle_steps, first.pile.settle_steps);
  EXPECT_EQ(next.snapshot.size(), first.snapshot.size());
  EXPECT_EQ(next.steps, std::llround(next.series.t.back() / pt.incline.dt));
  // Half a time unit after the first run's last row, at 40 degrees the
  // layer has gained a few per cent of its flow rate, not started from rest.
  const double q_end = first.series.flow_rate.back(), q_next = next.series.flow_rate.front();
  EXPECT_GT(q_end, 1.0);
  EXPECT_NEAR(q_next / q_end, 1.0, 0.05);
  EXPECT_GT(next.series.flow_rate.back(), q_end);
  // A start from another pile (other strip, other grain count) is refused.
  cdrheo::app::InclinePoint wider = pt, taller = pt;
  wider.pile.Lx_D = 8;
  taller.pile.H_D = 8;
  EXPECT_THROW(cdrheo::app::run_incline_point(wider, "test", true, &start), cdrheo::Error);
  EXPECT_THROW(cdrheo::app::run_incline_point(taller, "test", true, &start), cdrheo::Error);
}

TEST(InclineStatus, BadParametersAreErrors) {
  cdrheo::app::InclinePoint pt;
  pt.pile.H_D = 15;
  pt.bulk_margin_D = 10;  // no bulk left
  EXPECT_THROW(cdrheo::app::check_incline_point(pt), cdrheo::Error);
  pt = {};
  pt.incline.dt = -1;
  EXPECT_THROW(cdrheo::app::check_incline_point(pt), cdrheo::Error);
  pt = {};
  pt.t_avg = 3 * pt.block_time;  // fewer than 8 blocks
  EXPECT_THROW(cdrheo::app::check_incline_point(pt), cdrheo::Error);
  InclineParams p;
  p.theta_deg = 95;
  EXPECT_THROW(Incline(p, one_grain(1, 1, 0.7), PeriodicStrip(10)), cdrheo::Error);
  Grains g = one_grain(1, 1, 0.7);
  g.inv_m[0] = 0.0;  // infinite mass but finite inertia: inconsistent
  EXPECT_THROW(Incline(InclineParams{}, g, PeriodicStrip(10)), cdrheo::Error);
}

// The deposition solves to its own tolerance (its rest test needs a tight
// solve; at the flow's 1e-3 a 50 <D> frictionless pile never comes to rest)
// and hands the run back with the flow's tolerance and time step.
TEST(InclineDeposition, SettlesAtItsOwnToleranceAndRestoresTheRunsOne) {
  InclineParams p;
  p.tol = 1e-3;
  p.dt = 4e-3;
  cdrheo::PileOptions po;
  po.Lx_D = 8;
  po.H_D = 6;
  po.settle_dt = 8e-3;
  po.settle_tol = 1e-5;
  cdrheo::PileInfo info;
  const Incline s = cdrheo::make_settled_pile(po, p, cdrheo::Material{}, 3, &info);
  EXPECT_EQ(s.params().tol, 1e-3);
  EXPECT_EQ(s.params().dt, 4e-3);
  EXPECT_LT(info.ke_final, po.ke_rest);
  // The settling itself ran at settle_tol: a looser one gives another pile.
  po.settle_tol = 1e-2;
  cdrheo::PileInfo loose;
  (void)cdrheo::make_settled_pile(po, p, cdrheo::Material{}, 3, &loose);
  EXPECT_NE(info.settle_steps * 1.0 + info.height, loose.settle_steps * 1.0 + loose.height);
}
