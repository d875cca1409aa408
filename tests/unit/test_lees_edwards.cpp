// Lees-Edwards geometry (docs/conventions.md) and its use by SimpleShear.
// Convention: primitive cell [-L/2, L/2)^2, the image above (y + L) is
// shifted by +offset in x and moves at +gamma_dot L in x. So for i near the
// top and j near the bottom, j's nearest image is the one above:
//   l = (x_j + offset - x_i, y_j + L - y_i), reduced in x modulo L.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/grains.hpp"
#include "core/lees_edwards.hpp"
#include "core/material.hpp"
#include "measure/mechanics.hpp"
#include "scene/simple_shear.hpp"

namespace {

using cdrheo::Grains;
using cdrheo::LeesEdwardsCell;
using cdrheo::Separation;
using cdrheo::ShearParams;
using cdrheo::SimpleShear;

LeesEdwardsCell cell_with_offset(double L, double off) {
  LeesEdwardsCell c(L);
  c.set_offset(off);
  return c;
}

Grains two_grains(double r, double xa, double ya, double xb, double yb) {
  Grains g;
  g.resize(2);
  g.r = {r, r};
  cdrheo::set_mass_and_inertia(g);
  g.x = {xa, xb};
  g.y = {ya, yb};
  return g;
}

}  // namespace

// i at (1, 4.9), j at (1.5, -4.9), L = 10, offset 3: j's image above is at
// (4.5, 5.1), so l = (3.5, 0.2), image_y = +1 (not dy = 0.2 - L = -9.8).
TEST(LeesEdwards, SeparationAcrossTopUsesOffset) {
  const LeesEdwardsCell cell = cell_with_offset(10.0, 3.0);
  const Separation s = cell.separation(1.0, 4.9, 1.5, -4.9);
  EXPECT_NEAR(s.dy, 0.2, 1e-14);
  EXPECT_NEAR(s.dx, 3.5, 1e-14);
  EXPECT_EQ(s.image_y, 1);
  // Swapped: the negated vector, through the image below.
  const Separation r = cell.separation(1.5, -4.9, 1.0, 4.9);
  EXPECT_EQ(r.dx, -s.dx);
  EXPECT_EQ(r.dy, -s.dy);
  EXPECT_EQ(r.image_y, -1);
  // With offset 0 the same pair is a plain periodic neighbour: dx = 0.5.
  const Separation z = cell_with_offset(10.0, 0.0).separation(1.0, 4.9, 1.5, -4.9);
  EXPECT_NEAR(z.dx, 0.5, 1e-14);
  EXPECT_NEAR(z.dy, 0.2, 1e-14);
}

// Offset 8: image x = 3 + 8 = 11, dx = 11 - 4 = 7, reduced to 7 - 10 = -3.
TEST(LeesEdwards, SeparationReducesXAfterOffset) {
  const LeesEdwardsCell cell = cell_with_offset(10.0, 8.0);
  const Separation s = cell.separation(4.0, 4.75, 3.0, -4.75);
  EXPECT_NEAR(s.dx, -3.0, 1e-14);
  EXPECT_NEAR(s.dy, 0.5, 1e-14);
  const Separation r = cell.separation(3.0, -4.75, 4.0, 4.75);
  EXPECT_NEAR(r.dx, 3.0, 1e-14);
  EXPECT_NEAR(r.dy, -0.5, 1e-14);
  // Interior pair, plain x periodicity: (-4.5) -> (4.5): dx = -1, not 9.
  const Separation p = cell.separation(4.5, 0.0, -4.5, 0.0);
  EXPECT_NEAR(p.dx, 1.0, 1e-14);
  EXPECT_EQ(p.image_y, 0);
}

// The pair (1, 4.8) -> (1.3, 5.1) (j just above the cell) separated by
// (0.3, 0.3); after wrapping j into the cell the separation is unchanged.
// Same for the whole pair translated to the interior.
TEST(LeesEdwards, WrapPreservesSeparation) {
  const LeesEdwardsCell cell = cell_with_offset(10.0, 3.0);
  const Separation interior = cell.separation(1.0, -0.1, 1.3, 0.2);
  EXPECT_NEAR(interior.dx, 0.3, 1e-14);
  EXPECT_NEAR(interior.dy, 0.3, 1e-14);
  double xj = 1.3, yj = 5.1;
  cell.wrap(xj, yj);
  EXPECT_NEAR(xj, 1.3 - 3.0, 1e-14);
  EXPECT_NEAR(yj, 5.1 - 10.0, 1e-14);
  const Separation s = cell.separation(1.0, 4.8, xj, yj);
  EXPECT_NEAR(s.dx, interior.dx, 1e-13);
  EXPECT_NEAR(s.dy, interior.dy, 1e-13);
  EXPECT_EQ(s.image_y, 1);
}

TEST(LeesEdwards, WrapShiftsByOffsetAndKeepsHalfOpenCell) {
  const double L = 10.0;
  const LeesEdwardsCell cell = cell_with_offset(L, 3.0);
  struct Case { double x, y, xe, ye; };
  const Case cases[] = {
      {2.0, 5.2, -1.0, -4.8},    // out through the top: x - offset
      {-4.0, 5.2, 3.0, -4.8},    // ... then x reduced: -7 -> 3
      {2.0, -5.2, -5.0, 4.8},    // out through the bottom: x + offset = 5 -> -5
      {5.3, 0.0, -4.7, 0.0},     // plain x periodicity
      {-5.3, 1.0, 4.7, 1.0},
      {5.0, 0.0, -5.0, 0.0},     // x = L/2 is outside: maps to -L/2
      {0.0, 5.0, -3.0, -5.0},    // y = L/2 is outside: maps to -L/2
      {-5.0, -5.0, -5.0, -5.0},  // the corner -L/2 is inside
  };
  for (const Case& c : cases) {
    double x = c.x, y = c.y;
    cell.wrap(x, y);
    SCOPED_TRACE(testing::Message() << "(" << c.x << ", " << c.y << ")");
    EXPECT_NEAR(x, c.xe, 1e-14);
    EXPECT_NEAR(y, c.ye, 1e-14);
    EXPECT_GE(x, -L / 2);
    EXPECT_LT(x, L / 2);
    EXPECT_GE(y, -L / 2);
    EXPECT_LT(y, L / 2);
  }
}

// 10^6 increments of 0.0123: the offset stays in [0, L) and tracks the exact
// value fmod(k * 0.0123 * L, L) (compared on the circle). The accumulated
// round-off of 10^6 additions of a number of size L is at most ~1e6 ulp(L);
// measured worst circular difference: 1.4e-10 for L = 7.3 (stated bound
// 1e-9 L leaves margin and still fails on any wrong reduction).
TEST(LeesEdwards, OffsetStaysReducedOverManyIncrements) {
  const double L = 7.3, h = 0.0123;
  LeesEdwardsCell cell(L);
  double worst = 0.0;
  const long n = 1000000;
  for (long k = 1; k <= n; ++k) {
    cell.shear_by(h);
    const double off = cell.offset();
    ASSERT_GE(off, 0.0) << "step " << k;
    ASSERT_LT(off, L) << "step " << k;
    if (k % 997 == 0 || k == n) {
      const double exact = std::fmod(static_cast<double>(k) * h * L, L);
      double d = std::abs(off - exact);
      d = std::min(d, L - d);
      worst = std::max(worst, d);
    }
  }
  RecordProperty("offset_worst_abs_error", testing::PrintToString(worst));
  EXPECT_LT(worst, 1e-9 * L);
  // Negative increments (shearing backwards) are reduced too.
  cell.set_offset(0.05);
  cell.shear_by(-0.01);
  EXPECT_NEAR(cell.offset(), L + 0.05 - 0.073, 1e-14);
}

// A two-grain contact seen from grain id 0 towards id 1: +1, or -1 when the
// spatial sort of the grains (core/grain_order.hpp) stored it the other way
// round (n, t and dy flip; P_n, P_t do not).
double orientation(const SimpleShear& s) { return s.grains().id[s.contacts().i[0]] == 0 ? 1.0 : -1.0; }

// Two grains (R = 0.7, m = 1.96) touching across the top boundary with
// offset 1: i (grain 0) at (0.2, L/2 - 0.5), j's image above at
// (0.2 + s 0.84, L/2 + 0.62), so l = (s 0.84, 1.12), |l| = 1.4, n = (0.6 s, 0.8).
// Zero peculiar velocities: the only relative motion is the affine jump
// across the boundary, u_n = gamma_dot dy nx = 2 * 1.12 * 0.6 s = 1.344 s (gd = 2).
//  s = +1: the image moves away -> P_n = 0, grains stay at rest.
//  s = -1: pressed together -> P_n = -u_n / W_nn = 1.344 * 1.96 / 2 = 1.31712.
TEST(LeesEdwards, ShearContactAcrossTopBoundarySeesAffineJump) {
  const double gd = 2.0, off = 1.0;
  for (const double L : {4.3, 5.0, 8.0}) {  // all-pairs path (4.3) and cell-list paths
    for (const double s : {+1.0, -1.0}) {
      SCOPED_TRACE(testing::Message() << "L = " << L << ", s = " << s);
      const double xa = 0.2, ya = L / 2 - 0.5;
      Grains g = two_grains(0.7, xa, ya, xa + s * 0.84 - off, -L / 2 + 0.62);
      ShearParams p;
      p.gamma_dot = gd;
      p.dstrain = 1e-3;
      p.tol = 1e-12;
      SimpleShear sim(p, g, cell_with_offset(L, off));
      sim.step();
      const auto& c = sim.contacts();
      ASSERT_EQ(c.size(), 1u);
      EXPECT_EQ(sim.grains().id[c.i[0]] + sim.grains().id[c.j[0]], 1u);  // the pair {0, 1}
      const double o = orientation(sim);
      const double dy = o * c.dy[0], nx = o * c.nx[0], ny = o * c.ny[0];
      EXPECT_NEAR(dy, 1.12, 1e-13);  // image above, not 1.12 - L
      EXPECT_NEAR(nx, 0.6 * s, 1e-13);
      EXPECT_NEAR(ny, 0.8, 1e-13);
      EXPECT_NEAR(c.dist[0], 1.4, 1e-13);
      EXPECT_NEAR(c.gap[0], 0.0, 1e-13);
      EXPECT_NEAR(c.bias_n[0], c.gap[0] / sim.dt() + gd * 1.12 * 0.6 * s, 1e-9);
      const Grains q = sim.grains_by_id();
      if (s > 0) {
        EXPECT_EQ(c.pn[0], 0.0);
        EXPECT_EQ(q.vx[0], 0.0);
        EXPECT_EQ(q.vy[0], 0.0);
        EXPECT_EQ(q.vx[1], 0.0);
        EXPECT_EQ(q.vy[1], 0.0);
      } else {
        const double un = gd * dy * nx + c.gap[0] / sim.dt();
        EXPECT_NEAR(c.pn[0], -un * c.inv_wn[0], 1e-12);
        EXPECT_NEAR(c.pn[0], 1.344 * 1.96 / 2, 1e-9);
        // End-of-step: the solver closed the total normal velocity.
        const double dvx = q.vx[1] - q.vx[0], dvy = q.vy[1] - q.vy[0];
        EXPECT_NEAR(dvx * nx + dvy * ny + c.bias_n[0], 0.0, 1e-12);
        // j is pushed along +n = (-0.6, 0.8), i along -n.
        EXPECT_NEAR(q.vx[1], c.pn[0] * nx / 1.96, 1e-12);
        EXPECT_NEAR(q.vy[1], c.pn[0] * ny / 1.96, 1e-12);
        EXPECT_NEAR(q.vx[0], -q.vx[1], 1e-15);
        EXPECT_NEAR(q.vy[0], -q.vy[1], 1e-15);
        EXPECT_LT(q.vx[1], 0.0);
        EXPECT_GT(q.vy[1], 0.0);
      }
    }
  }
}

// Same geometry with mu = 0.4 (s = -1): the tangential bias holds the affine
// part -gd dy ny and the streaming rotation gd (R_i + R_j)/2:
// bias_t = -2*1.12*0.8 + 2*0.7 = -0.392. The contact sticks
// (|0.392 / W_tt| = 0.128 < mu P_n = 0.527) with P_t = +0.392 / W_tt.
TEST(LeesEdwards, ShearContactTangentialBiasAcrossBoundary) {
  const double gd = 2.0, off = 1.0, L = 5.0;
  Grains g = two_grains(0.7, 0.2, L / 2 - 0.5, 0.2 - 0.84 - off, -L / 2 + 0.62);
  ShearParams p;
  p.gamma_dot = gd;
  p.dstrain = 1e-3;
  p.mu = 0.4;
  p.tol = 1e-12;
  SimpleShear sim(p, g, cell_with_offset(L, off));
  sim.step();
  const auto& c = sim.contacts();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c.bias_t[0], -0.392, 1e-12);
  const double wtt = 3 * (2 / 1.96);
  EXPECT_NEAR(c.inv_wt[0], 1 / wtt, 1e-15);
  EXPECT_NEAR(c.pt[0], 0.392 / wtt, 1e-10);
  EXPECT_LT(std::abs(c.pt[0]), p.mu * c.pn[0]);
  const Grains& q = sim.grains();
  const double dvx = q.vx[1] - q.vx[0], dvy = q.vy[1] - q.vy[0];
  const double ut = -dvx * c.ny[0] + dvy * c.nx[0] - q.w[0] * 0.7 - q.w[1] * 0.7 + c.bias_t[0];
  EXPECT_NEAR(ut, 0.0, 1e-12);
  // Torques: both fluctuating spins change by -R P_t / I < 0.
  const double I = 1.96 * 0.49 / 2;
  EXPECT_NEAR(q.w[0], -0.7 * c.pt[0] / I, 1e-12);
  EXPECT_NEAR(q.w[1], -0.7 * c.pt[0] / I, 1e-12);
}

// A free grain crossing the top boundary during SimpleShear::step keeps its
// peculiar velocity (only the SLLOD term -h v_y acts on v_x, every step, the
// crossing step included), re-enters at the bottom, and sits at the lab-frame
// position (continuous trajectory) minus the current offset.
TEST(LeesEdwards, GrainCrossingTopKeepsPeculiarVelocity) {
  const double L = 5.0, gd = 1.0, h = 0.01, off0 = 0.7;
  Grains g;
  g.resize(1);
  g.r = {0.7};
  cdrheo::set_mass_and_inertia(g);
  g.x = {0.3};
  g.y = {L / 2 - 0.05};
  g.vx = {0.2};
  g.vy = {1.0};
  ShearParams p;
  p.gamma_dot = gd;
  p.dstrain = h;
  SimpleShear sim(p, g, cell_with_offset(L, off0));
  const double dt = sim.dt();
  // Continuous (unwrapped) trajectory, same SLLOD kinematics.
  double xc = 0.3, yc = L / 2 - 0.05, vx = 0.2;
  bool crossed = false;
  for (int k = 0; k < 20; ++k) {
    const double vx_before = sim.grains().vx[0];
    const double y_before = sim.grains().y[0];
    sim.step();
    vx -= h * 1.0;
    xc += dt * vx + h * yc;
    yc += dt * 1.0;
    const Grains& q = sim.grains();
    EXPECT_EQ(q.vy[0], 1.0);
    EXPECT_EQ(q.vx[0], vx_before - h * 1.0);
    if (q.y[0] < y_before) crossed = true;
    ASSERT_GE(q.y[0], -L / 2);
    ASSERT_LT(q.y[0], L / 2);
    ASSERT_GE(q.x[0], -L / 2);
    ASSERT_LT(q.x[0], L / 2);
    const double off = sim.cell().offset();
    EXPECT_NEAR(off, std::fmod(off0 + (k + 1) * h * L, L), 1e-12);
    if (yc >= L / 2) {
      EXPECT_NEAR(q.y[0], yc - L, 1e-12);
      double xe = xc - off;
      xe -= L * std::floor((xe + L / 2) / L);
      EXPECT_NEAR(q.x[0], xe, 1e-12);
    } else {
      EXPECT_NEAR(q.y[0], yc, 1e-12);
      EXPECT_NEAR(q.x[0], xc, 1e-12);
    }
  }
  EXPECT_TRUE(crossed);
  EXPECT_GT(yc, L / 2 + 0.1);
}

// A pressing pair (gap 0.05, l = 1.45 (-0.6, 0.8)) with a large strain step so
// that the affine flow closes the gap within the step: found in the interior,
// and with the whole configuration translated so the pair straddles the top
// (or bottom) boundary (the grain that leaves is wrapped with the offset),
// the contact has the same gap, branch vector and impulse.
TEST(LeesEdwards, TranslatedPairStraddlingBoundaryIsTheSameContact) {
  const double L = 6.0, off = 1.3, gd = 1.0;
  const double xa = 0.3, ya = 0.1, xb = 0.3 - 1.45 * 0.6, yb = 0.1 + 1.45 * 0.8;
  ShearParams p;
  p.gamma_dot = gd;
  p.dstrain = 0.1;  // gap/dt = 0.5 < |affine u_n| = 1.16*0.6 = 0.696
  p.tol = 1e-13;
  const LeesEdwardsCell cell = cell_with_offset(L, off);
  auto run = [&](double shift_y, double shift_x) {
    double x0 = xa + shift_x, y0 = ya + shift_y, x1 = xb + shift_x, y1 = yb + shift_y;
    cell.wrap(x0, y0);
    cell.wrap(x1, y1);
    SimpleShear sim(p, two_grains(0.7, x0, y0, x1, y1), cell);
    sim.step();
    EXPECT_EQ(sim.contacts().size(), 1u);
    return sim;
  };
  const SimpleShear ref = run(0.0, 0.0);
  const auto& r = ref.contacts();
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r.gap[0], 0.05, 1e-13);
  EXPECT_NEAR(r.dy[0], 1.16, 1e-13);
  EXPECT_GT(r.pn[0], 0.0);
  EXPECT_NEAR(r.pn[0], -(0.05 / ref.dt() - gd * 1.16 * 0.6) * r.inv_wn[0], 1e-12);
  // Top: grain 1 leaves through the top; bottom: grain 0 leaves through the bottom.
  for (const auto& [sy, sx] : {std::pair{L / 2 - 0.6, 0.0}, std::pair{L / 2 - 0.6, 2.1},
                               std::pair{-L / 2 - 0.6, 0.0}, std::pair{-L / 2 - 0.6, -1.7}}) {
    SCOPED_TRACE(testing::Message() << "shift (" << sx << ", " << sy << ")");
    const SimpleShear sim = run(sy, sx);
    const auto& c = sim.contacts();
    ASSERT_EQ(c.size(), 1u);
    // The pair really straddles the boundary in the primitive cell.
    EXPECT_GT(std::abs(sim.grains().y[1] - sim.grains().y[0]), L / 2);
    const double o = orientation(sim) * orientation(ref);
    EXPECT_NEAR(c.gap[0], r.gap[0], 1e-12);
    EXPECT_NEAR(c.dist[0], r.dist[0], 1e-12);
    EXPECT_NEAR(o * c.dy[0], r.dy[0], 1e-12);
    EXPECT_NEAR(o * c.nx[0], r.nx[0], 1e-12);
    EXPECT_NEAR(o * c.ny[0], r.ny[0], 1e-12);
    EXPECT_NEAR(c.pn[0], r.pn[0], 1e-10);
    EXPECT_NEAR(sim.grains_by_id().vx[1], ref.grains_by_id().vx[1], 1e-11);
    EXPECT_NEAR(sim.grains_by_id().vy[1], ref.grains_by_id().vy[1], 1e-11);
  }
}
