// Checkpoint and restart: a run stopped half-way and resumed from its
// checkpoint equals the uninterrupted run bit for bit; a checkpoint of
// another run, a corrupt file and a foreign HDF5 file are refused clearly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run/checkpoint.hpp"
#include "run/shear_point.hpp"
#include "store/shear_record.hpp"
#include "scene/packing.hpp"

using namespace cdrheo;
namespace fs = std::filesystem;

namespace {

app::ShearPoint point(double mu) {
  app::ShearPoint pt;
  pt.n = 100;
  pt.nu = 0.78;
  pt.strain = 0.2;
  pt.avg_from = 0.05;
  pt.snapshots = 3;
  pt.shear.mu = mu;
  return pt;
}

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("cdrheo-ckpt-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void expect_same_run(const app::ShearPointResult& a, const app::ShearPointResult& b) {
  const auto ca = a.series.columns(), cb = b.series.columns();
  const auto names = a.series.names();
  for (std::size_t k = 0; k < ca.size(); ++k) EXPECT_EQ(*ca[k], *cb[k]) << names[k];
  ASSERT_EQ(a.snapshots.size(), b.snapshots.size());
  for (std::size_t k = 0; k < a.snapshots.size(); ++k) {
    EXPECT_EQ(a.snapshots[k].grains.x, b.snapshots[k].grains.x);
    EXPECT_EQ(a.snapshots[k].grains.vx, b.snapshots[k].grains.vx);
    EXPECT_EQ(a.snapshots[k].grains.w, b.snapshots[k].grains.w);
    EXPECT_EQ(a.snapshots[k].cell.offset(), b.snapshots[k].cell.offset());
  }
  for (const auto& [name, me] : a.steady) EXPECT_EQ(me.mean, b.steady.at(name).mean) << name;
  EXPECT_EQ(a.capped_fraction, b.capped_fraction);
  EXPECT_EQ(a.max_overlap_over_D, b.max_overlap_over_D);
}

}  // namespace

class Restart : public testing::TestWithParam<double> {};

TEST_P(Restart, StopAndResumeEqualsUninterrupted) {
  const fs::path dir = scratch("resume");
  const app::ShearPoint pt = point(GetParam());
  const app::ShearPointResult whole = app::run_shear_point(pt, "whole", true);

  app::RunControl ctl;
  ctl.checkpoint = (dir / "run.ckpt").string();
  ctl.stop_after_strain = 0.1;
  EXPECT_THROW(app::run_shear_point(pt, "first half", true, ctl), app::Stopped);
  ASSERT_TRUE(fs::exists(ctl.checkpoint));
  EXPECT_NEAR(app::load_checkpoint(ctl.checkpoint).sim.steps * pt.shear.dstrain, 0.1, 1e-9);

  ctl.stop_after_strain = 1e300;
  const app::ShearPointResult resumed = app::run_shear_point(pt, "second half", true, ctl);
  expect_same_run(whole, resumed);
  EXPECT_FALSE(fs::exists(ctl.checkpoint));  // removed once complete
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Friction, Restart, testing::Values(0.0, 0.4));

TEST(Checkpoint, StateRoundTripContinuesBitIdentically) {
  const fs::path dir = scratch("state");
  Packing pk = make_packing(100, 0.8, Material{}, 3);
  ShearParams p;
  p.mu = 0.4;
  SimpleShear a(p, pk.grains, pk.cell), b(p, pk.grains, pk.cell);
  for (int k = 0; k < 150; ++k) a.step();
  app::ShearCheckpoint c;
  c.key = "test";
  c.sim = a.save_state();
  app::save_checkpoint((dir / "s.ckpt").string(), c);
  b.load_state(app::load_checkpoint((dir / "s.ckpt").string()).sim);
  for (int k = 0; k < 150; ++k) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.grains().x, b.grains().x);
  EXPECT_EQ(a.grains().vy, b.grains().vy);
  EXPECT_EQ(a.grains().w, b.grains().w);
  EXPECT_EQ(a.contacts().pn, b.contacts().pn);
  EXPECT_EQ(a.cell().offset(), b.cell().offset());
  EXPECT_EQ(a.steps(), b.steps());
  fs::remove_all(dir);
}

TEST(Checkpoint, OtherRunsCheckpointIsRefused) {
  const fs::path dir = scratch("other");
  app::RunControl ctl;
  ctl.checkpoint = (dir / "run.ckpt").string();
  ctl.stop_after_strain = 0.1;
  EXPECT_THROW(app::run_shear_point(point(0.0), "a", true, ctl), app::Stopped);
  app::ShearPoint other = point(0.0);
  other.nu = 0.76;
  try {
    app::run_shear_point(other, "b", true, ctl);
    FAIL() << "a checkpoint of another run was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("another run"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Checkpoint, CorruptAndForeignFilesAreRefused) {
  const fs::path dir = scratch("corrupt");
  const std::string text = (dir / "text.ckpt").string();
  { std::ofstream(text) << "garbage"; }
  EXPECT_THROW(app::load_checkpoint(text), Error);
  EXPECT_THROW(app::load_checkpoint((dir / "missing.ckpt").string()), Error);
  // A valid HDF5 file that is not a checkpoint (a sweep point file).
  app::ShearPoint pt = point(0.0);
  const app::ShearPointResult r = app::run_shear_point(pt, "x", true);
  const std::string foreign = (dir / "point.h5").string();
  app::save_point(foreign, r);
  try {
    app::load_checkpoint(foreign);
    FAIL() << "a point file was taken for a checkpoint";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a cdrheo shear checkpoint"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
