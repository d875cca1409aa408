// Runs from a given start configuration (RunControl::start, used by the
// work-precision benchmark): deterministic, the strain axis counted from the
// start, the start's cell offset carried on, and inconsistent requests refused.
#include <gtest/gtest.h>

#include <cmath>

#include "run/shear_point.hpp"
#include "base/error.hpp"

using namespace cdrheo;

namespace {

app::ShearPoint small_point() {
  app::ShearPoint pt;
  pt.n = 100;
  pt.nu = 0.78;
  pt.strain = 0.2;
  pt.avg_from = 0.05;
  pt.snapshots = 1;
  pt.energy = false;
  return pt;
}

}  // namespace

TEST(ShearStart, RunFromStartIsDeterministicAndContinuesTheCell) {
  const app::ShearPoint pt = small_point();
  const auto warm = app::run_shear_point(pt, "warm", true);
  const app::Snapshot start = warm.snapshots.back();
  app::RunControl ctl;
  ctl.start = &start;
  app::ShearPoint q = pt;
  q.strain = 0.1;
  q.shear.dstrain = 5e-4;
  const auto a = app::run_shear_point(q, "a", true, ctl);
  const auto b = app::run_shear_point(q, "b", true, ctl);
  EXPECT_EQ(a.series.p, b.series.p);
  EXPECT_EQ(a.snapshots.back().grains.x, b.snapshots.back().grains.x);
  ASSERT_GT(a.series.rows(), 0u);
  EXPECT_NEAR(a.series.strain.back(), 0.1, 1e-9);  // counted from the start
  const double L = start.cell.L();
  const double expect = std::fmod(start.cell.offset() + 0.1 * L, L);
  EXPECT_NEAR(a.snapshots.back().cell.offset(), expect, 1e-9 * L);
  EXPECT_GT(a.cpu_seconds, 0.0);
}

TEST(ShearStart, RefusesWrongSizeAndCheckpoints) {
  const app::ShearPoint pt = small_point();
  const auto warm = app::run_shear_point(pt, "warm", true);
  app::RunControl ctl;
  ctl.start = &warm.snapshots.back();
  app::ShearPoint other = pt;
  other.n = 90;
  EXPECT_THROW(app::run_shear_point(other, "n", true, ctl), Error);
  ctl.checkpoint = "/tmp/never-written.h5";
  EXPECT_THROW(app::run_shear_point(pt, "c", true, ctl), Error);
}
