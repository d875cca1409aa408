// The incline's geometry: the periodic strip (separation and wrap across the
// x boundary), the generalised Verlet list against brute force in both
// geometries (the strip, and the Lees-Edwards cell the shear runs use), and
// the rough base of touching fixed grains; the inlined rounding of the
// minimum image against std::nearbyint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "contact/verlet_list.hpp"
#include "base/error.hpp"
#include "core/lees_edwards.hpp"
#include "core/material.hpp"
#include "core/nearest_integer.hpp"
#include "core/periodic_strip.hpp"
#include "core/rng.hpp"
#include "scene/incline.hpp"

namespace {

using cdrheo::Grains;
using cdrheo::PeriodicStrip;

template <class Geometry>
std::vector<std::uint64_t> brute_force_pairs(const Grains& g, const Geometry& geo, double skin) {
  std::vector<std::uint64_t> p;
  for (std::uint32_t a = 0; a < g.size(); ++a)
    for (std::uint32_t b = a + 1; b < g.size(); ++b) {
      const auto s = geo.separation(g.x[a], g.y[a], g.x[b], g.y[b]);
      if (std::sqrt(s.dx * s.dx + s.dy * s.dy) - g.r[a] - g.r[b] < skin)
        p.push_back((static_cast<std::uint64_t>(a) << 32) | b);
    }
  return p;
}

Grains random_grains(std::size_t n, double x0, double x1, double y0, double y1, std::uint64_t seed) {
  cdrheo::Rng rng(seed);
  Grains g = cdrheo::make_grains(n, cdrheo::Material{}, rng);
  for (std::size_t k = 0; k < n; ++k) {
    g.x[k] = rng.uniform(x0, x1);
    g.y[k] = rng.uniform(y0, y1);
  }
  return g;
}

}  // namespace

TEST(PeriodicStrip, SeparationAcrossTheBoundary) {
  const PeriodicStrip s(10.0);
  auto d = s.separation(0.25, 1.0, 9.5, 3.0);  // j just left of the boundary: image at -0.5
  EXPECT_DOUBLE_EQ(d.dx, -0.75);
  EXPECT_DOUBLE_EQ(d.dy, 2.0);
  EXPECT_EQ(d.image_y, 0);
  d = s.separation(9.5, 0.0, 0.25, 0.0);  // and back: +0.75
  EXPECT_DOUBLE_EQ(d.dx, 0.75);
  d = s.separation(2.0, 0.0, 6.0, -4.0);  // inside: plain difference
  EXPECT_DOUBLE_EQ(d.dx, 4.0);
  EXPECT_DOUBLE_EQ(d.dy, -4.0);
  d = s.separation(1.0, 0.0, 27.0, 0.0);  // positions several periods apart reduce too
  EXPECT_NEAR(d.dx, -4.0, 1e-12);
  // y is never periodic: far apart in y stays far apart.
  d = s.separation(1.0, -100.0, 1.0, 100.0);
  EXPECT_DOUBLE_EQ(d.dy, 200.0);
}

// The inlined rounding of the minimum image gives std::nearbyint's value
// (and the same dx - q): ties to even, both signs, near the 2^51 switch,
// beyond it, NaN and infinity.
TEST(NearestInteger, SameAsNearbyint) {
  std::vector<double> q = {0.0, 0.3, 0.5, 0.7, 1.5, 2.5, -0.5, -1.5, -2.5, -0.7, 0.49999999999999994,
                           std::nextafter(0.5, 1.0), 1e15 + 0.5, 2251799813685247.5, 2251799813685248.0,
                           -2251799813685249.0, 1e300, -1e300};
  cdrheo::Rng rng(7);
  for (int k = 0; k < 100000; ++k) q.push_back(rng.uniform(-3.0, 3.0));
  for (const double v : q) {
    const double got = cdrheo::nearest_integer(v), want = std::nearbyint(v);
    EXPECT_EQ(got, want) << v;  // equal as numbers (a -0 may come out +0)
    EXPECT_EQ(v - got, v - want) << v;
  }
  EXPECT_TRUE(std::isnan(cdrheo::nearest_integer(std::nan(""))));
  EXPECT_EQ(cdrheo::nearest_integer(INFINITY), INFINITY);
}

TEST(PeriodicStrip, WrapIntoZeroToLx) {
  const PeriodicStrip s(10.0);
  auto w = [&](double x) {
    double y = 7.0;
    s.wrap(x, y);
    EXPECT_EQ(y, 7.0);  // y untouched
    return x;
  };
  EXPECT_DOUBLE_EQ(w(-0.5), 9.5);
  EXPECT_DOUBLE_EQ(w(10.5), 0.5);
  EXPECT_DOUBLE_EQ(w(35.0), 5.0);
  EXPECT_DOUBLE_EQ(w(-25.0), 5.0);
  EXPECT_EQ(w(10.0), 0.0);
  EXPECT_EQ(w(0.0), 0.0);
  for (double x : {-1e-18, -1e-300, 10.0 - 1e-15, std::nextafter(10.0, 0.0), -std::nextafter(0.0, 1.0)}) {
    const double v = w(x);
    EXPECT_GE(v, 0.0) << x;
    EXPECT_LT(v, 10.0) << x;
  }
}

TEST(VerletStrip, SameAsBruteForce) {
  for (const double Lx : {8.0, 28.0, 41.3}) {
    for (const double skin : {0.0, 0.14, 0.5}) {
      SCOPED_TRACE(testing::Message() << "Lx " << Lx << " skin " << skin);
      // Dense and spread out in y (rows), grains beyond the strip in x get wrapped first.
      Grains g = random_grains(300, -Lx, 2 * Lx, -3.0, 40.0, 11);
      const PeriodicStrip strip(Lx);
      for (std::size_t k = 0; k < g.size(); ++k) strip.wrap(g.x[k]);
      cdrheo::VerletList v(skin);
      v.build(g, strip);
      EXPECT_EQ(v.pairs(), brute_force_pairs(g, strip, skin));
      EXPECT_FALSE(v.pairs().empty());
    }
  }
}

TEST(VerletStrip, SmallSystemsAndNarrowStrips) {
  const PeriodicStrip strip(4.0);  // 2 x cutoff = 2 x (1.75 + 0.1) = 3.7 < 4: allowed, 2 columns
  Grains g = random_grains(40, 0.0, 4.0, 0.0, 30.0, 5);
  cdrheo::VerletList v(0.1);
  v.build(g, strip);
  EXPECT_EQ(v.pairs(), brute_force_pairs(g, strip, 0.1));
  Grains one = random_grains(1, 0.0, 4.0, 0.0, 1.0, 6);
  v.build(one, strip);
  EXPECT_TRUE(v.pairs().empty());
  Grains none;
  v.build(none, strip);
  EXPECT_TRUE(v.pairs().empty());
  // Narrower than twice the cutoff: refused (minimum image would be ambiguous).
  EXPECT_THROW(v.build(g, PeriodicStrip(3.5)), cdrheo::Error);
}

// The shear path of the shared cell-list code: Lees-Edwards images with
// offsets across the whole range, against brute force with the same
// separation function.
TEST(VerletLeesEdwards, SameAsBruteForceForAnyOffset) {
  const double L = 20.0;
  Grains g = random_grains(250, -L / 2, L / 2, -L / 2, L / 2, 3);
  for (const double off : {0.0, 0.37, 3.9, 10.0, 17.2, 19.999}) {
    cdrheo::LeesEdwardsCell cell(L);
    cell.set_offset(off);
    cdrheo::VerletList v(0.14);
    v.build(g, cell);
    EXPECT_EQ(v.pairs(), brute_force_pairs(g, cell, 0.14)) << "offset " << off;
  }
}

TEST(RoughBase, TouchingFixedGrainsClosingThePeriod) {
  const cdrheo::Material mat;
  for (const double Lx_D : {6.0, 20.0, 33.0}) {
    const double Lx = Lx_D * mat.mean_diameter();
    cdrheo::Rng rng(42);
    const Grains b = cdrheo::make_rough_base(Lx, mat, rng);
    ASSERT_EQ(b.size(), static_cast<std::size_t>(std::lround(Lx_D)));
    double sum = 0;
    const PeriodicStrip strip(Lx);
    for (std::size_t k = 0; k < b.size(); ++k) {
      EXPECT_EQ(b.inv_m[k], 0.0);
      EXPECT_EQ(b.inv_I[k], 0.0);
      EXPECT_EQ(b.y[k], 0.0);
      EXPECT_GE(b.r[k], mat.r_min());
      EXPECT_LE(b.r[k], mat.r_max());
      sum += 2 * b.r[k];
      const std::size_t n = (k + 1) % b.size();  // neighbour, across the boundary for the last
      const auto s = strip.separation(b.x[k], b.y[k], b.x[n], b.y[n]);
      EXPECT_NEAR(std::abs(s.dx), b.r[k] + b.r[n], 1e-12) << "grains " << k << ", " << n << " do not touch";
    }
    EXPECT_NEAR(sum, Lx, 1e-12);
  }
}
