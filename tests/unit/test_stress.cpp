// Stress tensor, temperature and the other read-only measurements
// (docs/conventions.md) on hand-made states with hand-computed values.
//   Sigma = (1/A) [ sum_i m_i v_i (x) v_i + sum_c l_c (x) P_c / dt ],
// compression positive; p = (xx + yy)/2, sigma = -(xy + yx)/2,
// normal_difference = (xx - yy)/2.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "contact/contact_set.hpp"
#include "core/grains.hpp"
#include "core/material.hpp"
#include "measure/mechanics.hpp"

namespace {

using cdrheo::ContactSet;
using cdrheo::Grains;
using cdrheo::Tensor2;

Grains disks(const std::vector<double>& r) {
  Grains g;
  g.resize(r.size());
  g.r = r;
  cdrheo::set_mass_and_inertia(g);
  return g;
}

// One contact with normal (nx, ny) (normalised here), distance d, impulses.
ContactSet one_contact(double nx, double ny, double d, double pn, double pt) {
  ContactSet c;
  c.resize(1);
  const double n = std::hypot(nx, ny);
  c.i[0] = 0;
  c.j[0] = 1;
  c.nx[0] = nx / n;
  c.ny[0] = ny / n;
  c.dist[0] = d;
  c.dy[0] = d * ny / n;
  c.pn[0] = pn;
  c.pt[0] = pt;
  return c;
}

}  // namespace

// Two unit-mass grains (R = 0.5) with v = (1, -2) and (-1, 2), A = 4:
// sum m v v = [[2, -4], [-4, 8]] -> /4 = [[0.5, -1], [-1, 2]].
// sum m vx vy < 0 (the velocity correlation of u_x = gd y flow) -> sigma = +1.
TEST(Stress, KineticStressByHand) {
  Grains g = disks({0.5, 0.5});
  g.vx = {1.0, -1.0};
  g.vy = {-2.0, 2.0};
  const Tensor2 s = cdrheo::kinetic_stress(g, 4.0);
  EXPECT_DOUBLE_EQ(s.xx, 0.5);
  EXPECT_DOUBLE_EQ(s.xy, -1.0);
  EXPECT_DOUBLE_EQ(s.yx, -1.0);
  EXPECT_DOUBLE_EQ(s.yy, 2.0);
  EXPECT_DOUBLE_EQ(s.pressure(), 1.25);
  EXPECT_DOUBLE_EQ(s.shear_stress(), 1.0);
  EXPECT_DOUBLE_EQ(s.normal_difference(), -0.75);
}

// Mass weighting: R = 0.7 (m = 1.96) and R = 0.875 (m = 3.0625).
TEST(Stress, KineticStressIsMassWeighted) {
  Grains g = disks({0.7, 0.875});
  g.vx = {2.0, 0.0};
  g.vy = {0.0, -1.0};
  const Tensor2 s = cdrheo::kinetic_stress(g, 2.0);
  EXPECT_NEAR(s.xx, 1.96 * 4 / 2, 1e-14);
  EXPECT_NEAR(s.yy, 3.0625 / 2, 1e-14);
  EXPECT_EQ(s.xy, 0.0);
  EXPECT_NEAR(s.pressure(), (3.92 + 1.53125) / 2, 1e-14);
}

// Normal impulse P_n = 2 along n = (0.6, 0.8), |l| = 1, dt = 0.5, A = 4:
// l (x) P = [[0.72, 0.96], [0.96, 1.28]], / (dt A = 2) ->
// [[0.36, 0.48], [0.48, 0.64]]; p = P_n |l| / (2 dt A) = 0.5 > 0 (repulsive
// contacts push outwards: compression positive).
TEST(Stress, ContactStressNormalImpulseByHand) {
  const ContactSet c = one_contact(0.6, 0.8, 1.0, 2.0, 0.0);
  for (const bool friction : {false, true}) {
    const Tensor2 s = cdrheo::contact_stress(c, 0.5, 4.0, friction);
    EXPECT_NEAR(s.xx, 0.36, 1e-15);
    EXPECT_NEAR(s.xy, 0.48, 1e-15);
    EXPECT_NEAR(s.yx, 0.48, 1e-15);
    EXPECT_NEAR(s.yy, 0.64, 1e-15);
    EXPECT_NEAR(s.pressure(), 0.5, 1e-15);
    EXPECT_GT(s.pressure(), 0.0);
    EXPECT_NEAR(s.shear_stress(), -0.48, 1e-15);
    EXPECT_NEAR(s.normal_difference(), -0.14, 1e-15);
  }
  // The 1/(dt A) factor: halving dt doubles the stress, doubling A halves it.
  const Tensor2 a = cdrheo::contact_stress(c, 0.25, 4.0, false);
  const Tensor2 b = cdrheo::contact_stress(c, 0.5, 8.0, false);
  EXPECT_NEAR(a.pressure(), 1.0, 1e-15);
  EXPECT_NEAR(b.pressure(), 0.25, 1e-15);
}

// A repulsive contact along the compressive axis of u_x = gd y, i.e. with
// branch vector along (1, -1) (such pairs approach: the lower one lags):
// l (x) P has xy = yx = -|l| P_n / 2 -> sigma = +|l| P_n / (2 dt A) > 0.
TEST(Stress, ContactAlongCompressiveAxisGivesPositiveShearStress) {
  const ContactSet c = one_contact(1.0, -1.0, 1.2, 3.0, 0.0);
  const Tensor2 s = cdrheo::contact_stress(c, 0.1, 6.0, false);
  EXPECT_NEAR(s.shear_stress(), 1.2 * 3.0 / 2 / 0.6, 1e-13);
  EXPECT_GT(s.shear_stress(), 0.0);
  EXPECT_NEAR(s.pressure(), 1.2 * 3.0 / 2 / 0.6, 1e-13);
  EXPECT_NEAR(s.normal_difference(), 0.0, 1e-14);
  // Along the extensional axis (1, 1): sigma < 0.
  const Tensor2 e = cdrheo::contact_stress(one_contact(1.0, 1.0, 1.2, 3.0, 0.0), 0.1, 6.0, false);
  EXPECT_LT(e.shear_stress(), 0.0);
}

// Tangential impulse: n = (1, 0), t = (0, 1), P_t = 1, |l| = 2, dt = 0.5,
// A = 2: l (x) P = [[0, 2], [0, 0]] / 1 -> xy = 2, yx = 0 (not symmetric),
// sigma = -(2 + 0)/2 = -1, p = 0. Ignored on the frictionless path.
TEST(Stress, ContactStressTangentialImpulse) {
  const ContactSet c = one_contact(1.0, 0.0, 2.0, 0.0, 1.0);
  const Tensor2 s = cdrheo::contact_stress(c, 0.5, 2.0, true);
  EXPECT_NEAR(s.xx, 0.0, 1e-15);
  EXPECT_NEAR(s.xy, 2.0, 1e-15);
  EXPECT_NEAR(s.yx, 0.0, 1e-15);
  EXPECT_NEAR(s.yy, 0.0, 1e-15);
  EXPECT_NEAR(s.shear_stress(), -1.0, 1e-15);
  EXPECT_NEAR(s.pressure(), 0.0, 1e-15);
  const Tensor2 f = cdrheo::contact_stress(c, 0.5, 2.0, false);
  EXPECT_EQ(f.xy, 0.0);
  EXPECT_EQ(f.shear_stress(), 0.0);

  // n = (0.6, 0.8), t = (-0.8, 0.6), P_n = 1, P_t = 0.5, |l| = 1, dt A = 1:
  // P = (0.6 - 0.4, 0.8 + 0.3) = (0.2, 1.1), l = (0.6, 0.8):
  // xx = 0.12, xy = 0.66, yx = 0.16, yy = 0.88.
  const ContactSet d = one_contact(0.6, 0.8, 1.0, 1.0, 0.5);
  const Tensor2 t = cdrheo::contact_stress(d, 1.0, 1.0, true);
  EXPECT_NEAR(t.xx, 0.12, 1e-15);
  EXPECT_NEAR(t.xy, 0.66, 1e-15);
  EXPECT_NEAR(t.yx, 0.16, 1e-15);
  EXPECT_NEAR(t.yy, 0.88, 1e-15);
  EXPECT_NEAR(t.shear_stress(), -0.41, 1e-15);
  EXPECT_NEAR(t.pressure(), 0.5, 1e-15);  // P_t does no normal work: p = P_n |l| / 2
}

// Contributions add over contacts: two contacts, the second along y.
TEST(Stress, ContactStressSumsOverContacts) {
  ContactSet c;
  c.resize(2);
  c.nx = {1.0, 0.0};
  c.ny = {0.0, 1.0};
  c.dist = {1.0, 1.5};
  c.pn = {2.0, 4.0};
  c.pt = {0.0, 0.0};
  const Tensor2 s = cdrheo::contact_stress(c, 1.0, 3.0, false);
  EXPECT_NEAR(s.xx, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(s.yy, 6.0 / 3.0, 1e-15);
  EXPECT_NEAR(s.normal_difference(), (2.0 - 6.0) / 6.0, 1e-15);
  EXPECT_NEAR(s.pressure(), (2.0 + 6.0) / 6.0, 1e-15);
}

// Velocities (1, 0), (0, 2), (-1, 1) with unequal masses (T is a grain
// average, not mass weighted): <v^2> = 7/3, <v> = (0, 1) -> T = 4/3.
// Spins w = (2, -1, 0) with R = (0.5, 0.7, 0.6): R w = (1, -0.7, 0),
// <R^2 w^2> = 1.49/3, <R w> = 0.1 -> + 0.5 (1.49/3 - 0.01).
TEST(Stress, GranularTemperatureByHand) {
  Grains g = disks({0.5, 0.7, 0.6});
  g.vx = {1.0, 0.0, -1.0};
  g.vy = {0.0, 2.0, 1.0};
  g.w = {2.0, -1.0, 0.0};
  EXPECT_NEAR(cdrheo::granular_temperature(g, false), 4.0 / 3.0, 1e-15);
  EXPECT_NEAR(cdrheo::granular_temperature(g, true), 4.0 / 3.0 + 0.5 * (1.49 / 3.0 - 0.01), 1e-15);
  // A common drift does not change T.
  for (auto& v : g.vx) v += 5.0;
  for (auto& v : g.w) v += 2.0;
  EXPECT_NEAR(cdrheo::granular_temperature(g, false), 4.0 / 3.0, 1e-13);
  // With w -> w + 2: R w = (2, 0.7, 1.2): <R^2w^2> = (4 + 0.49 + 1.44)/3,
  // <R w> = 3.9/3 = 1.3.
  EXPECT_NEAR(cdrheo::granular_temperature(g, true), 4.0 / 3.0 + 0.5 * (5.93 / 3.0 - 1.69), 1e-13);
}

// Isotropic velocity set (+-v along x and y, equal masses): no normal stress
// difference, no shear stress; xx = yy = p = 2 m v^2 / A, T = v^2.
TEST(Stress, IsotropicVelocitiesHaveNoNormalDifference) {
  Grains g = disks({0.6, 0.6, 0.6, 0.6});
  const double v = 1.7;
  g.vx = {v, -v, 0.0, 0.0};
  g.vy = {0.0, 0.0, v, -v};
  const Tensor2 s = cdrheo::kinetic_stress(g, 10.0);
  EXPECT_EQ(s.normal_difference(), 0.0);
  EXPECT_EQ(s.shear_stress(), 0.0);
  EXPECT_NEAR(s.xx, 2 * g.m[0] * v * v / 10.0, 1e-14);
  EXPECT_NEAR(s.pressure(), 2 * g.m[0] * v * v / 10.0, 1e-14);
  EXPECT_NEAR(cdrheo::granular_temperature(g, false), v * v, 1e-14);
}

TEST(Stress, KineticEnergyAndMomentumByHand) {
  Grains g = disks({0.5, 0.7});  // m = 1, 1.96; I = 0.125, 0.4802
  g.vx = {1.0, -0.5};
  g.vy = {2.0, 1.0};
  g.w = {4.0, -1.0};
  const double trans = 0.5 * (1 * 5.0) + 0.5 * 1.96 * 1.25;
  const double rot = 0.5 * 0.125 * 16.0 + 0.5 * 0.4802 * 1.0;
  EXPECT_NEAR(cdrheo::kinetic_energy(g, false), trans, 1e-14);
  EXPECT_NEAR(cdrheo::kinetic_energy(g, true), trans + rot, 1e-14);
  double px, py;
  cdrheo::peculiar_momentum(g, px, py);
  EXPECT_NEAR(px, 1.0 - 0.98, 1e-15);
  EXPECT_NEAR(py, 2.0 + 1.96, 1e-15);
}
