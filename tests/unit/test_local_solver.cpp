// The NLGS local solver on hand-built two- and three-disk problems
// (docs/conventions.md). Every expected number is computed by hand from the
// conventions: n from i to j, t = (-ny, nx), P_n, P_t exerted by i on j
// (j receives +P, i receives -P), torque on both disks -R P_t.
//
// Radius 0.5 gives m = 4 r^2 = 1, I = m r^2 / 2 = 1/8, so W_nn = 2 and
// W_tt = W_nn + r^2/I_i + r^2/I_j = 2 + 2 + 2 = 6 are exact in binary and
// most checks below can be (nearly) exact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "contact/contact_set.hpp"
#include "contact/nlgs.hpp"
#include "core/grains.hpp"
#include "core/material.hpp"

namespace {

using cdrheo::ContactSet;
using cdrheo::Grains;
using cdrheo::SolverParams;
using cdrheo::SolveResult;

Grains disks(const std::vector<double>& r) {
  Grains g;
  g.resize(r.size());
  g.r = r;
  cdrheo::set_mass_and_inertia(g);
  return g;
}

// Appends contact (a, b) with geometry from the current positions and
// bias_n = gap / dt, bias_t = 0.
void add_contact(ContactSet& c, const Grains& g, std::uint32_t a, std::uint32_t b, double dt) {
  const std::size_t k = c.size();
  c.resize(k + 1);
  const double dx = g.x[b] - g.x[a], dy = g.y[b] - g.y[a];
  const double d = std::hypot(dx, dy);
  c.i[k] = a;
  c.j[k] = b;
  c.nx[k] = dx / d;
  c.ny[k] = dy / d;
  c.dist[k] = d;
  c.gap[k] = d - g.r[a] - g.r[b];
  c.dy[k] = dy;
  c.bias_n[k] = c.gap[k] / dt;
  c.bias_t[k] = 0.0;
  c.pn[k] = 0.0;
  c.pt[k] = 0.0;
}

// End-of-step relative velocities at contact k, recomputed from the grains.
double normal_velocity(const ContactSet& c, const Grains& g, std::size_t k) {
  const auto a = c.i[k], b = c.j[k];
  return (g.vx[b] - g.vx[a]) * c.nx[k] + (g.vy[b] - g.vy[a]) * c.ny[k];
}
double tangential_velocity(const ContactSet& c, const Grains& g, std::size_t k) {
  const auto a = c.i[k], b = c.j[k];
  const double tx = -c.ny[k], ty = c.nx[k];
  return (g.vx[b] - g.vx[a]) * tx + (g.vy[b] - g.vy[a]) * ty - g.w[a] * g.r[a] - g.w[b] * g.r[b];
}

SolverParams params(double mu, double tol = 1e-12, int max_sweeps = 1000) {
  SolverParams p;
  p.mu = mu;
  p.tol = tol;
  p.max_sweeps = max_sweeps;
  return p;
}

}  // namespace

// Two equal disks (R = 0.7, m = 1.96) touching along x, approaching head on
// at +-v. Perfectly inelastic: u_n = 0 after the solve, both at rest, and
// P_n = m v_rel / 2 = 1.96 * 2.5 / 2.
TEST(LocalSolver, HeadOnTouchingIsPerfectlyInelastic) {
  Grains g = disks({0.7, 0.7});
  g.x = {-0.7, 0.7};
  const double v = 1.25;
  g.vx = {v, -v};
  ContactSet c;
  add_contact(c, g, 0, 1, 1e-3);
  cdrheo::prepare_delassus(c, g, false);
  EXPECT_DOUBLE_EQ(c.inv_wn[0], 1.96 / 2);  // 1 / (1/m + 1/m)

  const double px0 = g.m[0] * g.vx[0] + g.m[1] * g.vx[1];
  const double py0 = g.m[0] * g.vy[0] + g.m[1] * g.vy[1];
  const SolveResult res = cdrheo::nlgs_solve(c, g, params(0.0));
  EXPECT_TRUE(res.converged);

  EXPECT_NEAR(normal_velocity(c, g, 0), 0.0, 1e-15);  // e_n = 0
  EXPECT_NEAR(c.pn[0], 1.96 * (2 * v) / 2, 1e-14);    // m v_rel / 2
  EXPECT_GT(c.pn[0], 0.0);                             // i pushes j away (+n)
  EXPECT_NEAR(g.vx[0], 0.0, 1e-15);
  EXPECT_NEAR(g.vx[1], 0.0, 1e-15);
  EXPECT_EQ(g.vy[0], 0.0);
  EXPECT_EQ(g.vy[1], 0.0);
  EXPECT_EQ(c.pt[0], 0.0);
  EXPECT_NEAR(g.m[0] * g.vx[0] + g.m[1] * g.vx[1], px0, 1e-15);
  EXPECT_NEAR(g.m[0] * g.vy[0] + g.m[1] * g.vy[1], py0, 1e-15);
}

// Same, with an oblique normal and a moving centre of mass: the relative
// normal velocity is removed, the centre-of-mass velocity and the tangential
// relative velocity (mu = 0) are untouched, momentum conserved to round-off.
TEST(LocalSolver, ObliqueNormalConservesMomentumAndKeepsTangentialMotion) {
  Grains g = disks({0.5, 0.5});
  g.x = {0.1, 0.7};  // n = (0.6, 0.8), distance 1 = r_i + r_j
  g.y = {-0.3, 0.5};
  g.vx = {0.7, -0.4};
  g.vy = {0.9, -0.6};
  ContactSet c;
  add_contact(c, g, 0, 1, 1e-2);
  cdrheo::prepare_delassus(c, g, false);
  const double un0 = normal_velocity(c, g, 0);
  const double ut0 = tangential_velocity(c, g, 0);
  ASSERT_LT(un0, 0.0);
  const double px0 = g.vx[0] + g.vx[1], py0 = g.vy[0] + g.vy[1];  // m = 1
  cdrheo::nlgs_solve(c, g, params(0.0));
  // gap is round-off (|gap| ~ 1e-16), bias_n = gap/dt ~ 1e-14.
  EXPECT_NEAR(normal_velocity(c, g, 0) + c.bias_n[0], 0.0, 1e-14);
  EXPECT_NEAR(c.pn[0], -(un0 + c.bias_n[0]) / 2.0, 1e-14);
  EXPECT_NEAR(tangential_velocity(c, g, 0), ut0, 1e-14);
  EXPECT_NEAR(g.vx[0] + g.vx[1], px0, 1e-15);
  EXPECT_NEAR(g.vy[0] + g.vy[1], py0, 1e-15);
}

// Gap anticipation (Signorini on g + dt u_n >= 0): a pair a gap g apart
// that would close it within the step ends with u_n = -g/dt exactly (it
// arrives just touching); one that would not gets no impulse at all.
TEST(LocalSolver, GapAnticipation) {
  const double gap = 0.01, v = 4.0;  // closing speed 2v = 8
  for (const double dt : {0.01 /* 2v dt = 0.08 > g */, 0.0005 /* 2v dt = 0.004 < g */}) {
    Grains g = disks({0.5, 0.5});
    g.x = {-0.5 - gap / 2, 0.5 + gap / 2};
    g.vx = {v, -v};
    const std::vector<double> vx0 = g.vx;
    ContactSet c;
    add_contact(c, g, 0, 1, dt);
    ASSERT_NEAR(c.gap[0], gap, 1e-15);
    cdrheo::prepare_delassus(c, g, false);
    cdrheo::nlgs_solve(c, g, params(0.0));
    if (2 * v * dt > gap) {
      SCOPED_TRACE("closes within the step");
      EXPECT_NEAR(normal_velocity(c, g, 0), -c.gap[0] / dt, 1e-13);
      EXPECT_NEAR(normal_velocity(c, g, 0), -1.0, 1e-12);  // -g/dt = -0.01/0.01
      EXPECT_NEAR(c.pn[0], (2 * v - gap / dt) / 2.0, 1e-12);  // (8 - 1) / W_nn
    } else {
      SCOPED_TRACE("stays open");
      EXPECT_EQ(c.pn[0], 0.0);
      EXPECT_EQ(g.vx, vx0);
    }
  }
}

// A separating pair: no impulse and velocities unchanged bit for bit, also
// with friction on and a large tangential slip.
TEST(LocalSolver, SeparatingPairGetsNoImpulse) {
  for (const double mu : {0.0, 0.4}) {
    Grains g = disks({0.5, 0.7});
    g.x = {0.0, 0.72};
    g.y = {0.0, 0.96};  // n = (0.6, 0.8), touching (dist 1.2)
    g.vx = {-0.3, 0.5};
    g.vy = {0.1, 0.9};  // (v_j - v_i).n = 0.48 + 0.64 > 0
    g.w = {3.0, -2.0};
    const Grains before = g;
    ContactSet c;
    add_contact(c, g, 0, 1, 1e-3);
    cdrheo::prepare_delassus(c, g, mu > 0);
    const SolveResult res = cdrheo::nlgs_solve(c, g, params(mu));
    EXPECT_TRUE(res.converged);
    EXPECT_EQ(c.pn[0], 0.0);
    EXPECT_EQ(c.pt[0], 0.0);
    EXPECT_EQ(g.vx, before.vx);
    EXPECT_EQ(g.vy, before.vy);
    EXPECT_EQ(g.w, before.w);
  }
}

// Oblique approach with mu = 0.4, n = (0.6, 0.8), t = (-0.8, 0.6): j comes
// in with normal speed V = 1 and tangential speed U. P_n = V / W_nn = 1/2,
// the stick impulse would be -U / W_tt = -U/6, the Coulomb bound mu P_n = 0.2.
//  - U = 0.6 < 1.2: sticks, P_t = -0.1, u_t = 0 after the solve,
//    w_i = w_j = -R P_t / I = -0.5 * (-0.1) * 8 = +0.4.
//  - U = 3 > 1.2: slides, P_t = -mu P_n = -0.2 exactly (opposing u_t > 0),
//    w_i = w_j = +0.8, u_t = U - W_tt mu P_n = 3 - 1.2 = 1.8 (same sign).
TEST(LocalSolver, CoulombStickAndSlide) {
  const double mu = 0.4, V = 1.0;
  const double nx = 0.6, ny = 0.8, tx = -0.8, ty = 0.6;
  for (const double U : {0.6, 3.0}) {
    SCOPED_TRACE(U);
    Grains g = disks({0.5, 0.5});
    g.x = {0.0, nx};
    g.y = {0.0, ny};
    g.vx = {0.0, -V * nx + U * tx};
    g.vy = {0.0, -V * ny + U * ty};
    ContactSet c;
    add_contact(c, g, 0, 1, 1e-3);
    cdrheo::prepare_delassus(c, g, true);
    // W_tt = (1/m_i + 1/m_j) * 3 for I = m R^2 / 2.
    EXPECT_EQ(c.inv_wt[0], 1.0 / 6.0);
    EXPECT_EQ(c.inv_wn[0], 0.5);
    ASSERT_NEAR(tangential_velocity(c, g, 0), U, 1e-15);
    const double px0 = g.vx[0] + g.vx[1], py0 = g.vy[0] + g.vy[1];

    const SolveResult res = cdrheo::nlgs_solve(c, g, params(mu));
    EXPECT_TRUE(res.converged);
    EXPECT_NEAR(c.pn[0], 0.5, 1e-14);
    EXPECT_NEAR(normal_velocity(c, g, 0) + c.bias_n[0], 0.0, 1e-14);
    const bool stick = U / 6.0 < mu * c.pn[0];
    if (stick) {
      SCOPED_TRACE("stick");
      EXPECT_NEAR(tangential_velocity(c, g, 0), 0.0, 1e-14);
      EXPECT_LT(std::abs(c.pt[0]), mu * c.pn[0]);
      EXPECT_NEAR(c.pt[0], -U / 6.0, 1e-14);
      EXPECT_NEAR(g.w[0], 0.4, 1e-13);
      EXPECT_NEAR(g.w[1], 0.4, 1e-13);
    } else {
      SCOPED_TRACE("slide");
      EXPECT_EQ(c.pt[0], -mu * c.pn[0]);  // exactly on the cone, opposing u_t > 0
      EXPECT_NEAR(c.pt[0], -0.2, 1e-14);
      EXPECT_NEAR(g.w[0], 0.8, 1e-13);
      EXPECT_NEAR(g.w[1], 0.8, 1e-13);
      EXPECT_NEAR(tangential_velocity(c, g, 0), 1.8, 1e-13);
    }
    // Velocities: j gets +P/m, i gets -P/m with P = P_n n + P_t t.
    const double Px = c.pn[0] * nx + c.pt[0] * tx, Py = c.pn[0] * ny + c.pt[0] * ty;
    EXPECT_NEAR(g.vx[0], -Px, 1e-14);
    EXPECT_NEAR(g.vy[0], -Py, 1e-14);
    EXPECT_NEAR(g.vx[1], -V * nx + U * tx + Px, 1e-14);
    EXPECT_NEAR(g.vy[1], -V * ny + U * ty + Py, 1e-14);
    EXPECT_NEAR(g.vx[0] + g.vx[1], px0, 1e-15);
    EXPECT_NEAR(g.vy[0] + g.vy[1], py0, 1e-15);
  }
}

// Sliding with the opposite tangential direction and unequal disks: P_t
// flips sign, the torques -R P_t / I follow it.
TEST(LocalSolver, SlidingImpulseOpposesSlipForUnequalDisks) {
  const double mu = 0.4;
  Grains g = disks({0.5, 0.7});
  g.x = {0.0, 1.2};  // n = (1, 0), t = (0, 1)
  g.vx = {1.0, 0.0};
  g.vy = {0.0, -5.0};  // u_t = -5 (j slides down relative to i)
  ContactSet c;
  add_contact(c, g, 0, 1, 1e-3);
  cdrheo::prepare_delassus(c, g, true);
  const double mi = 1.0, mj = 1.96, Ii = 0.125, Ij = 1.96 * 0.49 / 2;
  EXPECT_NEAR(c.inv_wt[0], 1.0 / (3 * (1 / mi + 1 / mj)), 1e-15);
  cdrheo::nlgs_solve(c, g, params(mu));
  const double pn = 1.0 / (1 / mi + 1 / mj);
  EXPECT_NEAR(c.pn[0], pn, 1e-14);
  EXPECT_EQ(c.pt[0], mu * c.pn[0]);  // slip u_t < 0 -> P_t > 0
  EXPECT_NEAR(g.w[0], -0.5 * mu * pn / Ii, 1e-13);
  EXPECT_NEAR(g.w[1], -0.7 * mu * pn / Ij, 1e-13);
  EXPECT_LT(tangential_velocity(c, g, 0), 0.0);  // still sliding the same way
}

// Unequal masses: P_n = v_rel / (1/m_i + 1/m_j), momentum conserved.
TEST(LocalSolver, UnequalMassesReducedMass) {
  Grains g = disks({0.5, 0.875});  // m = 1 and 3.0625
  g.x = {0.0, 1.375};
  const double vrel = 2.0;
  g.vx = {1.5, 1.5 - vrel};
  ContactSet c;
  add_contact(c, g, 0, 1, 1e-3);
  cdrheo::prepare_delassus(c, g, false);
  const double p0 = g.m[0] * g.vx[0] + g.m[1] * g.vx[1];
  cdrheo::nlgs_solve(c, g, params(0.0));
  EXPECT_NEAR(c.pn[0], vrel / (1.0 / 1.0 + 1.0 / 3.0625), 1e-14);
  EXPECT_NEAR(g.vx[0], g.vx[1], 1e-14);
  // Common final velocity = centre-of-mass velocity.
  EXPECT_NEAR(g.vx[0], p0 / (1.0 + 3.0625), 1e-14);
  EXPECT_NEAR(g.m[0] * g.vx[0] + g.m[1] * g.vx[1], p0, 1e-14);
}

// mu = 0: the frictionless path never touches w or P_t, whatever the slip.
TEST(LocalSolver, FrictionlessLeavesRotationAlone) {
  Grains g = disks({0.5, 0.5});
  g.x = {0.0, 0.6};
  g.y = {0.0, 0.8};
  g.vx = {0.0, -0.6 - 2.4};
  g.vy = {0.0, -0.8 + 1.8};
  g.w = {0.25, -1.5};
  const std::vector<double> w0 = g.w;
  ContactSet c;
  add_contact(c, g, 0, 1, 1e-3);
  cdrheo::prepare_delassus(c, g, false);
  cdrheo::nlgs_solve(c, g, params(0.0));
  EXPECT_GT(c.pn[0], 0.0);
  EXPECT_EQ(c.pt[0], 0.0);
  EXPECT_EQ(g.w, w0);
}

// Three disks in a row, 0 moving into 1 and 2 at rest: Gauss-Seidel needs
// several sweeps (contact (0,1) is disturbed again by (1,2)). One sweep with
// a tight tolerance must report converged = false; with enough sweeps all
// three end at the common velocity v/3.
TEST(LocalSolver, ChainNeedsSeveralSweepsAndReportsTheCap) {
  auto chain = [] {
    Grains g = disks({0.5, 0.5, 0.5});
    g.x = {-1.0, 0.0, 1.0};
    g.vx = {3.0, 0.0, 0.0};
    return g;
  };
  {
    Grains g = chain();
    ContactSet c;
    add_contact(c, g, 0, 1, 1e-3);
    add_contact(c, g, 1, 2, 1e-3);
    cdrheo::prepare_delassus(c, g, false);
    const SolveResult res = cdrheo::nlgs_solve(c, g, params(0.0, 1e-10, 1));
    EXPECT_FALSE(res.converged);
    EXPECT_EQ(res.sweeps, 1);
    EXPECT_GT(res.residual, 1e-10);
    // After one sweep: (0,1) -> both 1.5, then (1,2) -> both 0.75.
    EXPECT_NEAR(g.vx[0], 1.5, 1e-15);
    EXPECT_NEAR(g.vx[1], 0.75, 1e-15);
    EXPECT_NEAR(g.vx[2], 0.75, 1e-15);
  }
  {
    Grains g = chain();
    ContactSet c;
    add_contact(c, g, 0, 1, 1e-3);
    add_contact(c, g, 1, 2, 1e-3);
    cdrheo::prepare_delassus(c, g, false);
    const SolveResult res = cdrheo::nlgs_solve(c, g, params(0.0, 1e-10, 1000));
    EXPECT_TRUE(res.converged);
    EXPECT_GT(res.sweeps, 1);
    EXPECT_LE(res.residual, 1e-10);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(g.vx[k], 1.0, 1e-9);
    // Impulses of the exact solution: 0 loses 2, 2 gains 1.
    EXPECT_NEAR(c.pn[0], 2.0, 1e-9);
    EXPECT_NEAR(c.pn[1], 1.0, 1e-9);
  }
}

// Warm start: applying the converged impulses to the original velocities
// (apply_impulses) reproduces the solved velocities, and a solve from there
// converges in one sweep without changing the impulses. Catches a sign or
// lever-arm mismatch between apply_impulses and the solver.
TEST(LocalSolver, WarmStartMatchesSolver) {
  const double mu = 0.4;
  Grains g0 = disks({0.5, 0.7});
  g0.x = {0.0, 0.72};
  g0.y = {0.0, 0.96};
  g0.vx = {0.3, -0.5 + 0.4};
  g0.vy = {0.2, -0.9 - 0.1};
  g0.w = {0.5, -0.7};
  for (const double U : {0.0, 3.0}) {  // U = 0 sticks, U = 3 slides
    Grains g = g0;
    g.vx[1] += -0.8 * U;
    g.vy[1] += 0.6 * U;
    const Grains start = g;
    ContactSet c;
    add_contact(c, g, 0, 1, 1e-3);
    cdrheo::prepare_delassus(c, g, true);
    cdrheo::nlgs_solve(c, g, params(mu, 1e-14));
    ASSERT_GT(c.pn[0], 0.0);
    ASSERT_NE(c.pt[0], 0.0);
    Grains h = start;
    cdrheo::apply_impulses(c, h, true);
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(h.vx[k], g.vx[k], 1e-14);
      EXPECT_NEAR(h.vy[k], g.vy[k], 1e-14);
      EXPECT_NEAR(h.w[k], g.w[k], 1e-13);
    }
    const double pn = c.pn[0], pt = c.pt[0];
    const SolveResult res = cdrheo::nlgs_solve(c, h, params(mu, 1e-12));
    EXPECT_TRUE(res.converged);
    EXPECT_EQ(res.sweeps, 1);
    EXPECT_NEAR(c.pn[0], pn, 1e-13);
    EXPECT_NEAR(c.pt[0], pt, 1e-13);
  }
}

TEST(LocalSolver, EmptyContactSetIsConverged) {
  Grains g = disks({0.5});
  ContactSet c;
  const SolveResult res = cdrheo::nlgs_solve(c, g, params(0.4));
  EXPECT_TRUE(res.converged);
  EXPECT_EQ(res.sweeps, 0);
}
