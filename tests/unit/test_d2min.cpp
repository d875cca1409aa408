// D^2_min (Falk & Langer; paper Section V.B.2), the mirror x -> -x used for
// the reversed shear of figure 12, and the set statistics of the black
// grains (clusters, overlap against the hypergeometric null).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "base/error.hpp"
#include "core/grains.hpp"
#include "core/lees_edwards.hpp"
#include "core/material.hpp"
#include "core/rng.hpp"
#include "measure/clusters.hpp"
#include "measure/d2min.hpp"
#include "scene/packing.hpp"
#include "scene/simple_shear.hpp"

namespace {

using cdrheo::Grains;
using cdrheo::LeesEdwardsCell;
using cdrheo::Material;
using cdrheo::Separation;
using cdrheo::measure::d2min;
using cdrheo::measure::D2minResult;
using cdrheo::measure::mirror_x;

constexpr double kCutoff = 2.8;  // two mean diameters

// A random packing at nu = 0.8 (its cell has offset 0), given an offset.
cdrheo::Packing packing(std::size_t n, std::uint64_t seed, double offset) {
  cdrheo::Packing pk = cdrheo::make_packing(n, 0.8, Material{}, seed);
  pk.cell.set_offset(offset);
  for (std::size_t k = 0; k < pk.grains.size(); ++k) pk.cell.wrap(pk.grains.x[k], pk.grains.y[k]);
  return pk;
}

// The affine simple shear x -> x + gamma y of the whole cell: every grain
// and the image offset (+gamma L), then wrapped into the primitive cell.
void affine_shear(Grains& g, LeesEdwardsCell& cell, double gamma) {
  cell.set_offset(cell.offset() + gamma * cell.L());
  for (std::size_t k = 0; k < g.size(); ++k) {
    g.x[k] += gamma * g.y[k];
    cell.wrap(g.x[k], g.y[k]);
  }
}

// Scale of D^2 for an O(1) non-affine motion: neighbours x cutoff^2.
double d2_scale(const D2minResult& r, std::size_t k) { return r.neighbours[k] * kCutoff * kCutoff; }

// Small grains in a large cell (no image in reach), for hand-made cases.
Grains hand_grains(const std::vector<double>& x, const std::vector<double>& y) {
  Grains g;
  g.resize(x.size());
  g.x = x;
  g.y = y;
  std::fill(g.r.begin(), g.r.end(), 0.1);
  cdrheo::set_mass_and_inertia(g);
  return g;
}

}  // namespace

// An exactly affine simple shear of a random configuration, including the
// Lees-Edwards images (the offset moves by gamma L, grains wrap through the
// top and bottom): D^2 = 0 to round-off for every grain, and the local map
// recovered is J = [[1, gamma], [0, 1]]. Checked for a starting offset not
// zero, positive and negative strains, and a strain large enough that many
// grains cross the top/bottom boundary.
TEST(D2min, ZeroForAffineShearAcrossLeesEdwardsBoundary) {
  for (double off : {0.0, 3.7}) {
    const cdrheo::Packing a = packing(300, 5, off);
    for (double gamma : {0.05, -0.05, 0.15, 0.6}) {
      SCOPED_TRACE(testing::Message() << "offset " << off << " gamma " << gamma);
      Grains g = a.grains;
      LeesEdwardsCell cell = a.cell;
      affine_shear(g, cell, gamma);
      // Grains did move through the boundary: the configuration is not just a relabelling.
      const D2minResult r = d2min(a.grains, a.cell, g, cell, kCutoff);
      const double L = a.cell.L();
      std::size_t near_edge = 0;
      for (std::size_t k = 0; k < g.size(); ++k) {
        ASSERT_TRUE(std::isfinite(r.d2[k])) << "grain " << k;
        EXPECT_GE(r.neighbours[k], 6) << "grain " << k;
        EXPECT_LT(r.d2[k], 1e-24 * d2_scale(r, k)) << "grain " << k << " at y = " << a.grains.y[k];
        EXPECT_NEAR(r.jxx[k], 1.0, 1e-12);
        EXPECT_NEAR(r.jxy[k], gamma, 1e-12);
        EXPECT_NEAR(r.jyx[k], 0.0, 1e-12);
        EXPECT_NEAR(r.jyy[k], 1.0, 1e-12);
        near_edge += std::abs(a.grains.y[k]) > L / 2 - kCutoff;  // neighbours through the top/bottom images
      }
      EXPECT_GT(near_edge, 30u);
    }
  }
}

// A translation (through the periodic and Lees-Edwards boundaries) on top of
// the shear is still affine: D^2 = 0.
TEST(D2min, ZeroForShearPlusTranslation) {
  const cdrheo::Packing a = packing(300, 6, 1.3);
  Grains g = a.grains;
  LeesEdwardsCell cell = a.cell;
  affine_shear(g, cell, 0.1);
  for (std::size_t k = 0; k < g.size(); ++k) {
    g.x[k] += 5.3;
    g.y[k] += 4.1;  // pushes grains through the top
    cell.wrap(g.x[k], g.y[k]);
  }
  const D2minResult r = d2min(a.grains, a.cell, g, cell, kCutoff);
  for (std::size_t k = 0; k < g.size(); ++k) EXPECT_LT(r.d2[k], 1e-24 * d2_scale(r, k)) << "grain " << k;
}

// A plain displacement field that is not affine: D^2 > 0 everywhere it
// acts, and the grains are matched by id, not by index (the later
// configuration reversed gives the same result).
TEST(D2min, MatchesGrainsById) {
  const cdrheo::Packing a = packing(200, 8, 2.0);
  Grains g = a.grains;
  LeesEdwardsCell cell = a.cell;
  affine_shear(g, cell, 0.05);
  for (std::size_t k = 0; k < g.size(); ++k) {
    g.x[k] += 0.05 * std::sin(g.y[k]);
    cell.wrap(g.x[k], g.y[k]);
  }
  const D2minResult r = d2min(a.grains, a.cell, g, cell, kCutoff);
  Grains rev = g;
  for (auto* v : {&rev.x, &rev.y, &rev.vx, &rev.vy, &rev.w, &rev.r, &rev.m, &rev.inv_m, &rev.inv_I})
    std::reverse(v->begin(), v->end());
  std::reverse(rev.id.begin(), rev.id.end());
  const D2minResult s = d2min(a.grains, a.cell, rev, cell, kCutoff);
  std::size_t positive = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    EXPECT_EQ(r.d2[k], s.d2[k]);
    positive += r.d2[k] > 1e-8;
  }
  EXPECT_GT(positive, g.size() / 2);
  Grains bad = g;
  bad.id[3] = bad.id[4];
  EXPECT_THROW(d2min(a.grains, a.cell, bad, cell, kCutoff), cdrheo::Error);
}

// Hand case. Grain 0 at the origin, grains 1..4 at (1,0), (0,1), (-1,0),
// (0,-1); cutoff 1.5 (so 1 and 3 are not neighbours, |d| = 2; the
// diagonal pairs are, |d| = sqrt 2). Grain 1 moves by (e, 0).
//  - grain 0: A = rows d_n, A^T A = 2 I, sum d0 d1^T = [[2+e, 0], [0, 2]],
//    J = diag(1 + e/2, 1); residuals (e/2)^2 for grains 1 and 3:
//    D^2 = e^2/2.
//  - grain 1 (neighbours 0, 2, 4 at (-1, 0), (-1, 1), (-1, -1)): all later
//    vectors are (-1-e, y): J = diag(1+e, 1) fits exactly, D^2 = 0.
//  - grain 3: nothing moved relative to it: D^2 = 0.
//  - grain 2 (neighbours 0, 1, 3 at (0,-1), (1,-1), (-1,-1); later (1+e,-1)):
//    A^T A = diag(2, 3), sum d0 d1^T = [[2+e, 0], [-e, 3]], J = [[1+e/2, -e/3], [0, 1]],
//    residuals (e/3)^2, (e/6)^2, (e/6)^2: D^2 = e^2/6; grain 4 by symmetry.
// Done in the middle of a large cell, and again with the cluster straddling
// the top/bottom boundary of a cell with offset 7.3 (grains above the top
// wrapped to the bottom, x shifted by -offset).
TEST(D2min, HandComputedNonAffineMove) {
  const double e = 0.1, L = 40.0;
  const std::vector<double> x0 = {0, 1, 0, -1, 0}, y0 = {0, 0, 1, 0, -1};
  const double expect[] = {e * e / 2, 0.0, e * e / 6, 0.0, e * e / 6};
  for (double yc : {0.0, L / 2 - 0.4}) {
    SCOPED_TRACE(testing::Message() << "cluster at y = " << yc);
    LeesEdwardsCell cell(L);
    cell.set_offset(yc == 0 ? 0.0 : 7.3);
    Grains a = hand_grains(x0, y0), b = a;
    b.x[1] += e;
    for (Grains* g : {&a, &b})
      for (std::size_t k = 0; k < g->size(); ++k) {
        g->x[k] += 3.0;
        g->y[k] += yc;
        cell.wrap(g->x[k], g->y[k]);
      }
    if (yc != 0) {
      EXPECT_LT(a.y[2], 0.0);  // grain 2 went through the top
    }
    const D2minResult r = d2min(a, cell, b, cell, 1.5);
    const int nb[] = {4, 3, 3, 3, 3};
    for (std::size_t k = 0; k < 5; ++k) {
      EXPECT_EQ(r.neighbours[k], nb[k]) << "grain " << k;
      EXPECT_NEAR(r.d2[k], expect[k], 1e-15) << "grain " << k;
      EXPECT_NEAR(r.d2_per_neighbour[k], expect[k] / nb[k], 1e-15);
    }
    EXPECT_NEAR(r.jxx[0], 1 + e / 2, 1e-14);
    EXPECT_NEAR(r.jxy[2], -e / 3, 1e-14);
  }
}

// Fewer than two neighbours, or neighbours on one line: no affine fit.
TEST(D2min, DegenerateNeighbourhoodIsNaN) {
  const LeesEdwardsCell cell(40.0);
  const Grains a = hand_grains({0, 1, 2, 10}, {0, 0, 0, 10});
  const D2minResult r = d2min(a, cell, a, cell, 1.5);
  EXPECT_TRUE(std::isnan(r.d2[0]));  // one neighbour
  EXPECT_TRUE(std::isnan(r.d2[1]));  // two, collinear with it
  EXPECT_TRUE(std::isnan(r.d2[3]));  // none
  EXPECT_EQ(r.neighbours[1], 2);
  EXPECT_THROW(d2min(a, cell, a, cell, 25.0), cdrheo::Error);  // cutoff beyond L/2
}

// Rigid rotation + translation: (i) applied to the earlier configuration it
// is an affine map, D^2 = 0 with J the rotation; (ii) applied to both
// configurations of a non-affine pair it leaves D^2 unchanged. A cluster of
// 60 grains in a cell much larger than it (no image in reach), as a rotation
// is not a map of the periodic cell onto itself.
TEST(D2min, InvariantUnderRigidRotationAndTranslation) {
  cdrheo::Rng rng(42);
  std::vector<double> x, y;
  while (x.size() < 60) {  // a random cluster in a disk of radius 6
    const double px = rng.uniform(-6, 6), py = rng.uniform(-6, 6);
    if (px * px + py * py < 36) {
      x.push_back(px);
      y.push_back(py);
    }
  }
  const LeesEdwardsCell cell(200.0);
  const Grains a = hand_grains(x, y);
  Grains b = a;
  for (std::size_t k = 0; k < b.size(); ++k) {  // a non-affine motion
    b.x[k] += 0.03 * b.y[k] + 0.02 * rng.uniform(-1, 1);
    b.y[k] += 0.02 * rng.uniform(-1, 1);
  }
  auto rigid = [](Grains g, double th, double tx, double ty) {
    for (std::size_t k = 0; k < g.size(); ++k) {
      const double px = g.x[k], py = g.y[k];
      g.x[k] = std::cos(th) * px - std::sin(th) * py + tx;
      g.y[k] = std::sin(th) * px + std::cos(th) * py + ty;
    }
    return g;
  };
  const double th = 0.7;
  const D2minResult z = d2min(a, cell, rigid(a, th, 4.0, -9.0), cell, kCutoff);
  const D2minResult r = d2min(a, cell, b, cell, kCutoff);
  const D2minResult s = d2min(rigid(a, th, 4.0, -9.0), cell, rigid(b, th, -30.0, 11.0), cell, kCutoff);
  std::size_t fitted = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (std::isnan(r.d2[k])) continue;
    ++fitted;
    EXPECT_LT(z.d2[k], 1e-24 * d2_scale(z, k));
    EXPECT_NEAR(z.jxx[k], std::cos(th), 1e-12);
    EXPECT_NEAR(z.jyx[k], std::sin(th), 1e-12);
    EXPECT_GT(r.d2[k], 1e-6);
    EXPECT_NEAR(s.d2[k], r.d2[k], 1e-10 * r.d2[k]) << "grain " << k;
    EXPECT_EQ(s.neighbours[k], r.neighbours[k]);
  }
  EXPECT_GT(fitted, 50u);
}

// Mirroring twice gives the configuration back: positions and velocities
// exactly (x -> -x -> x; the wrap moves only x = -L/2), the offset to
// round-off (L - (L - offset)).
TEST(Mirror, TwiceIsIdentity) {
  cdrheo::Packing a = packing(200, 9, 5.1);
  cdrheo::Rng rng(3);
  for (std::size_t k = 0; k < a.grains.size(); ++k) {
    a.grains.vx[k] = rng.uniform(-1, 1);
    a.grains.vy[k] = rng.uniform(-1, 1);
    a.grains.w[k] = rng.uniform(-1, 1);
  }
  Grains g = a.grains;
  LeesEdwardsCell cell = a.cell;
  mirror_x(g, cell);
  EXPECT_NEAR(cell.offset(), a.cell.L() - 5.1, 1e-13);
  mirror_x(g, cell);
  EXPECT_NEAR(cell.offset(), a.cell.offset(), 1e-13);
  EXPECT_EQ(g.x, a.grains.x);
  EXPECT_EQ(g.y, a.grains.y);
  EXPECT_EQ(g.vx, a.grains.vx);
  EXPECT_EQ(g.vy, a.grains.vy);
  EXPECT_EQ(g.w, a.grains.w);
  EXPECT_EQ(g.id, a.grains.id);
}

// Every pair separation of the mirror is (-dx, dy) of the original's, also
// for pairs through the top/bottom images (the offset turned into -offset).
TEST(Mirror, ReflectsEverySeparation) {
  const cdrheo::Packing a = packing(200, 10, 2.9);
  Grains g = a.grains;
  LeesEdwardsCell cell = a.cell;
  mirror_x(g, cell);
  std::size_t across = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = i + 1; j < g.size(); ++j) {
      const Separation s = a.cell.separation(a.grains.x[i], a.grains.y[i], a.grains.x[j], a.grains.y[j]);
      if (s.dx * s.dx + s.dy * s.dy > 16) continue;
      const Separation m = cell.separation(g.x[i], g.y[i], g.x[j], g.y[j]);
      EXPECT_NEAR(m.dx, -s.dx, 1e-12);
      EXPECT_NEAR(m.dy, s.dy, 1e-12);
      EXPECT_EQ(m.image_y, s.image_y);
      across += s.image_y != 0;
    }
  EXPECT_GT(across, 20u);
}

// The mirror trick for an affine map: the mirror of the configuration
// sheared by +gamma is the mirror of the original sheared by -gamma (same
// grain positions and same offset, on the circle of the cell).
TEST(Mirror, PositiveShearOfMirrorIsNegativeShearOfOriginal) {
  const cdrheo::Packing a = packing(200, 11, 4.4);
  const double gamma = 0.07;
  Grains neg = a.grains;  // original sheared by -gamma, then mirrored
  LeesEdwardsCell neg_cell = a.cell;
  affine_shear(neg, neg_cell, -gamma);
  mirror_x(neg, neg_cell);
  Grains pos = a.grains;  // mirrored, then sheared by +gamma
  LeesEdwardsCell pos_cell = a.cell;
  mirror_x(pos, pos_cell);
  affine_shear(pos, pos_cell, gamma);
  const double L = a.cell.L();
  const double doff = pos_cell.offset() - neg_cell.offset();
  EXPECT_NEAR(doff - L * std::nearbyint(doff / L), 0.0, 1e-12);
  for (std::size_t k = 0; k < pos.size(); ++k) {
    const Separation s = pos_cell.separation(pos.x[k], pos.y[k], neg.x[k], neg.y[k]);
    EXPECT_NEAR(s.dx, 0.0, 1e-12) << "grain " << k;
    EXPECT_NEAR(s.dy, 0.0, 1e-12) << "grain " << k;
  }
}

// D^2 is invariant under the reflection: the maps of a pair of
// configurations and of their mirrors agree grain by grain. The pair comes
// from the engine (a short run through the Lees-Edwards boundary).
TEST(Mirror, D2minInvariantUnderReflection) {
  cdrheo::Packing a = packing(200, 12, 0.0);
  cdrheo::ShearParams p;
  cdrheo::SimpleShear sim(p, a.grains, a.cell);
  for (int k = 0; k < 60; ++k) sim.step();
  const Grains g0 = sim.grains();
  const LeesEdwardsCell c0 = sim.cell();
  for (int k = 0; k < 50; ++k) sim.step();
  const D2minResult r = d2min(g0, c0, sim.grains(), sim.cell(), kCutoff);
  Grains m0 = g0, m1 = sim.grains();
  LeesEdwardsCell mc0 = c0, mc1 = sim.cell();
  mirror_x(m0, mc0);
  mirror_x(m1, mc1);
  const D2minResult s = d2min(m0, mc0, m1, mc1, kCutoff);
  double biggest = 0;
  for (std::size_t k = 0; k < g0.size(); ++k) {
    ASSERT_TRUE(std::isfinite(r.d2[k]));
    EXPECT_NEAR(s.d2[k], r.d2[k], 1e-9 * r.d2[k] + 1e-20) << "grain " << k;
    EXPECT_EQ(s.neighbours[k], r.neighbours[k]);
    EXPECT_NEAR(s.jxy[k], -r.jxy[k], 1e-9);  // the local shear changes sign
    biggest = std::max(biggest, r.d2[k]);
  }
  EXPECT_GT(biggest, 1e-4);  // the engine's motion is not affine
}

// The engine shears the mirror with +gamma_dot; mirrored back, the run is a
// negative shear of the original: the image offset went back by gamma L and
// the grains, started with no peculiar velocity (so they move with the
// flow), were displaced by about -gamma y (measured slope -1.033 gamma for
// this packing; the forward run of the original gives +0.974 gamma).
// Offset 0: the packing was made for it (no overlaps through the images).
TEST(Mirror, EngineShearOfMirrorIsReversedShear) {
  const cdrheo::Packing a = packing(200, 13, 0.0);
  Grains g = a.grains;
  LeesEdwardsCell cell = a.cell;
  mirror_x(g, cell);
  cdrheo::ShearParams p;
  cdrheo::SimpleShear sim(p, g, cell);
  const int steps = 40;
  for (int k = 0; k < steps; ++k) sim.step();
  const double gamma = steps * p.dstrain;
  Grains back = sim.grains_by_id();
  LeesEdwardsCell back_cell = sim.cell();
  mirror_x(back, back_cell);
  const double L = a.cell.L();
  const double doff = back_cell.offset() - (a.cell.offset() - gamma * L);
  EXPECT_NEAR(doff - L * std::nearbyint(doff / L), 0.0, 1e-9 * L);
  // Least-squares slope of the x displacement against y, grains away from the top and bottom.
  double sy = 0, sd = 0, syy = 0, syd = 0, n = 0;
  for (std::size_t k = 0; k < back.size(); ++k) {
    if (std::abs(a.grains.y[k]) > L / 2 - 1.5) continue;
    double dx = back.x[k] - a.grains.x[k];
    dx -= L * std::nearbyint(dx / L);
    const double yy = a.grains.y[k];
    sy += yy;
    sd += dx;
    syy += yy * yy;
    syd += yy * dx;
    n += 1;
  }
  const double slope = (n * syd - sy * sd) / (n * syy - sy * sy);
  EXPECT_NEAR(slope, -gamma, 0.1 * gamma);
}

// Clusters on a hand-made chain: grains 0-1-2 linked, 3 alone, 4-5 linked.
TEST(Clusters, ComponentsAndSizes) {
  const LeesEdwardsCell cell(40.0);
  Grains g = hand_grains({0, 0.25, 0.5, 5, 10, 10.25}, {0, 0, 0, 0, 0, 0});
  const auto graph = cdrheo::measure::near_neighbours(g, cell, 0.1);  // reach 0.3
  EXPECT_EQ(graph.edges(), 3u);
  const auto st = cdrheo::measure::clusters(graph, {1, 1, 1, 1, 1, 1});
  EXPECT_EQ(st.sizes, (std::vector<std::size_t>{3, 2, 1}));
  EXPECT_EQ(st.largest, 3u);
  EXPECT_EQ(st.singletons, 1u);
  EXPECT_DOUBLE_EQ(st.mean_size, 2.0);
  EXPECT_DOUBLE_EQ(st.weighted_mean_size, 14.0 / 6.0);
  EXPECT_EQ(st.histogram(), (std::vector<std::size_t>{0, 1, 1, 1}));
  // Unmarking the middle of the chain splits it.
  const auto st2 = cdrheo::measure::clusters(graph, {1, 0, 1, 0, 1, 1});
  EXPECT_EQ(st2.sizes, (std::vector<std::size_t>{2, 1, 1}));
  EXPECT_EQ(st2.label[1], -1);
  // Linked through the Lees-Edwards top/bottom boundary.
  LeesEdwardsCell le(40.0);
  le.set_offset(3.0);
  Grains h = hand_grains({1.0, 0.0}, {19.9, 0.0});
  h.x[1] = 1.0 - 3.0;  // the image above of grain 1 sits at (1.0, 20.1)
  h.y[1] = -19.9;
  EXPECT_EQ(cdrheo::measure::near_neighbours(h, le, 0.1).edges(), 1u);
}

// Hypergeometric null, by hand: N = 10, |A| = |B| = 5, |A n B| = 4.
// expected 2.5, sd^2 = 5*5*5*5 / (100 * 9) = 0.6944, z = 1.5/0.8333 = 1.8;
// P(X >= 4) = [C(5,4) C(5,1) + C(5,5) C(5,0)] / C(10,5) = 26/252.
TEST(Clusters, OverlapAgainstHypergeometricNull) {
  const std::vector<char> a = {1, 1, 1, 1, 1, 0, 0, 0, 0, 0};
  const std::vector<char> b = {1, 1, 1, 1, 0, 1, 0, 0, 0, 0};
  const auto o = cdrheo::measure::set_overlap(a, b);
  EXPECT_EQ(o.both, 4u);
  EXPECT_DOUBLE_EQ(o.expected, 2.5);
  EXPECT_NEAR(o.sd, std::sqrt(625.0 / 900.0), 1e-14);
  EXPECT_NEAR(o.z, 1.8, 1e-12);
  EXPECT_NEAR(o.ratio, 1.6, 1e-14);
  EXPECT_NEAR(o.p_upper, 26.0 / 252.0, 1e-12);
  EXPECT_NEAR(o.p_lower, 1.0 - 1.0 / 252.0, 1e-12);
  EXPECT_NEAR(o.jaccard, 4.0 / 6.0, 1e-14);
}

// Random placement: on a graph with no edges every cluster is a singleton;
// the null is reproducible from its seed.
TEST(Clusters, RandomNull) {
  const LeesEdwardsCell cell(40.0);
  const Grains g = hand_grains({0, 2, 4, 6, 8, 10}, {0, 0, 0, 0, 0, 0});
  const auto graph = cdrheo::measure::near_neighbours(g, cell, 0.1);
  const auto nl = cdrheo::measure::random_cluster_null(graph, 3, 20, 1);
  EXPECT_DOUBLE_EQ(nl.mean_size, 1.0);
  EXPECT_DOUBLE_EQ(nl.mean_size_sd, 0.0);
  const cdrheo::Packing a = packing(200, 14, 0.0);
  const auto full = cdrheo::measure::near_neighbours(a.grains, a.cell, 0.28);
  const auto n1 = cdrheo::measure::random_cluster_null(full, 40, 50, 7);
  const auto n2 = cdrheo::measure::random_cluster_null(full, 40, 50, 7);
  EXPECT_EQ(n1.mean_size, n2.mean_size);
  EXPECT_GT(n1.mean_size, 1.0);
  // All grains marked: one cluster of N (the packing is connected at this reach).
  EXPECT_EQ(cdrheo::measure::clusters(full, std::vector<char>(200, 1)).largest, 200u);
}
