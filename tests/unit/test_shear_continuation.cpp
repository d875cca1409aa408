// Runs continued from a configuration (run/shear_continuation.hpp): the
// configurations at the asked strains, deterministic and independent of
// which later strains were asked too; the reversed run as the mirror of the
// forward run of the mirrored start, its offset moving backwards; the
// strains refused; the start velocities zeroed or scaled.
#include <gtest/gtest.h>

#include <cmath>

#include "base/error.hpp"
#include "core/material.hpp"
#include "measure/d2min.hpp"
#include "run/shear_continuation.hpp"
#include "scene/packing.hpp"

namespace app = cdrheo::app;

namespace {

app::Snapshot start() {
  cdrheo::Packing pk = cdrheo::make_packing(100, 0.8, cdrheo::Material{}, 11);
  pk.cell.set_offset(1.7);
  for (std::size_t k = 0; k < pk.grains.size(); ++k) pk.cell.wrap(pk.grains.x[k], pk.grains.y[k]);
  return {0.0, pk.cell, pk.grains};
}

// Distance between two offsets modulo L.
double offset_gap(double a, double b, double L) {
  const double d = std::fmod(std::abs(a - b), L);
  return std::min(d, L - d);
}

const double kD = cdrheo::Material{}.mean_diameter();

}  // namespace

TEST(ShearContinuation, KeepsEveryAskedStrainAndEachEqualsAShorterRun) {
  const app::Snapshot s = start();
  const cdrheo::ShearParams p;  // dstrain 1e-3
  const auto c = app::continue_shear(s, p, {0.01, 0.02}, kD);
  EXPECT_EQ(c.steps, 20);
  ASSERT_EQ(c.at.size(), 2u);
  EXPECT_TRUE(c.engine_at.empty());
  const double L = s.cell.L();
  for (int k = 0; k < 2; ++k) {
    const double strain = 0.01 * (k + 1);
    EXPECT_NEAR(c.at[k].strain, strain, 1e-15);
    EXPECT_LT(offset_gap(c.at[k].cell.offset(), s.cell.offset() + strain * L, L), 1e-9 * L);
  }
  const auto shorter = app::continue_shear(s, p, {0.01}, kD);
  EXPECT_EQ(shorter.steps, 10);
  EXPECT_EQ(shorter.at[0].grains.x, c.at[0].grains.x);
  EXPECT_EQ(shorter.at[0].grains.vy, c.at[0].grains.vy);
  EXPECT_EQ(c.start.grains.x, s.grains.x);
  EXPECT_GE(c.max_overlap_over_D, 0.0);
  EXPECT_LE(c.capped, c.steps);
}

TEST(ShearContinuation, ReversedIsTheMirrorOfTheMirroredForwardRun) {
  const app::Snapshot s = start();
  const cdrheo::ShearParams p;
  const auto r = app::continue_shear(s, p, {0.01}, kD, true);
  app::Snapshot m = s;
  cdrheo::measure::mirror_x(m.grains, m.cell);
  const auto f = app::continue_shear(m, p, {0.01}, kD);
  EXPECT_EQ(r.engine_start.grains.x, m.grains.x);
  EXPECT_EQ(r.engine_at[0].grains.x, f.at[0].grains.x);
  EXPECT_EQ(r.steps, f.steps);
  EXPECT_EQ(r.capped, f.capped);
  EXPECT_EQ(r.max_overlap_over_D, f.max_overlap_over_D);
  // Back in the original frame: x and v~_x flip sign, the offset went backwards.
  EXPECT_NEAR(r.at[0].strain, -0.01, 1e-15);
  const double L = s.cell.L();
  EXPECT_LT(offset_gap(r.at[0].cell.offset(), s.cell.offset() - 0.01 * L, L), 1e-9 * L);
  for (std::size_t k = 0; k < s.grains.size(); ++k) {
    EXPECT_NEAR(std::abs(std::remainder(r.at[0].grains.x[k] + f.at[0].grains.x[k], L)), 0.0, 1e-9 * L) << k;
    EXPECT_EQ(r.at[0].grains.vx[k], -f.at[0].grains.vx[k]) << k;
  }
  const auto both = app::continue_both_ways(s, p, {0.01, 0.02}, {0.01}, kD);
  EXPECT_EQ(both.steps(), 30);
  EXPECT_EQ(both.reversed.at[0].grains.x, r.at[0].grains.x);
}

TEST(ShearContinuation, RefusesStrainsOffTheStepGridOrOutOfOrder) {
  const app::Snapshot s = start();
  const cdrheo::ShearParams p;
  EXPECT_THROW(app::continue_shear(s, p, {0.0105}, kD), cdrheo::Error);
  EXPECT_THROW(app::continue_shear(s, p, {0.0}, kD), cdrheo::Error);
  EXPECT_THROW(app::continue_shear(s, p, {0.02, 0.01}, kD), cdrheo::Error);
}

TEST(ShearContinuation, StartVelocitiesZeroedOrScaled) {
  app::Snapshot s = start();
  for (std::size_t k = 0; k < s.grains.size(); ++k) {
    s.grains.vx[k] = 0.1 * static_cast<double>(k);
    s.grains.vy[k] = -0.2;
    s.grains.w[k] = 0.5;
  }
  const app::Snapshot z = app::on_affine_flow(s), d = app::with_rate_scaled(s, 2.0);
  for (std::size_t k = 0; k < s.grains.size(); ++k) {
    EXPECT_EQ(z.grains.vx[k], 0.0);
    EXPECT_EQ(z.grains.vy[k], 0.0);
    EXPECT_EQ(z.grains.w[k], 0.0);
    EXPECT_EQ(z.grains.x[k], s.grains.x[k]);
    EXPECT_EQ(d.grains.vx[k], 2 * s.grains.vx[k]);
    EXPECT_EQ(d.grains.vy[k], -0.4);
    EXPECT_EQ(d.grains.w[k], 1.0);
    EXPECT_EQ(d.grains.y[k], s.grains.y[k]);
  }
  EXPECT_EQ(z.cell.offset(), s.cell.offset());
}
