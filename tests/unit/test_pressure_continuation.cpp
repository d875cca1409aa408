// Continued pressure-controlled points (ShearPoint::start_from, the study's
// pressure_sweep.continue_below_I): which points continue which, keys that
// name the whole chain, replica r continuing replica r, a run that starts
// where its predecessor ended, bit for bit what a run from that final
// configuration gives, cached once; and the inputs refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "base/error.hpp"
#include "run/point_keys.hpp"
#include "store/replicas.hpp"
#include "store/shear_sweep.hpp"
#include "study/pressure_sweeps.hpp"
#include "study/study.hpp"

using namespace cdrheo;

namespace {

// The quick study's numerics at N = 100 over strain 1.5: a chain of three
// inertial numbers (0.1, 0.05, 0.02), the last two continued.
app::PressureSweepSettings tiny_chain() {
  app::PressureSweepSettings s;
  app::apply_pressure_sweep_preset(app::load_study(app::studies_dir() + "/quick.toml"), s, "");
  s.base.n = 100;
  s.base.strain = 1.5;
  s.base.avg_from = 0.5;
  s.base.shear.pressure_hold_strain = 0.2;
  s.continue_below_I = 0.08;
  s.frictions = {{0.0, {0.1, 0.05, 0.02}, {0.79}}};
  return s;
}

}  // namespace

TEST(PressureContinuation, PointsBelowTheLimitContinueThePointBefore) {
  const std::vector<app::ShearPoint> pts = app::pressure_sweep(tiny_chain(), 0.0);
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_FALSE(pts[0].start_from);
  ASSERT_TRUE(pts[1].start_from && pts[2].start_from);
  // Every predecessor keeps its final configuration; the last point need not.
  EXPECT_EQ(pts[0].snapshots, 1);
  EXPECT_EQ(pts[1].snapshots, 1);
  EXPECT_EQ(pts[2].snapshots, 0);
  EXPECT_EQ(app::point_key(*pts[1].start_from), app::point_key(pts[0]));
  EXPECT_EQ(app::point_key(*pts[2].start_from), app::point_key(pts[1]));
  // One simulation version ends the whole key (the chain's inputs come before it).
  const std::string k2 = app::point_key(pts[2]);
  EXPECT_EQ(k2.find("; simulation="), k2.rfind("; simulation="));
  EXPECT_LT(k2.rfind("start_from={"), k2.find("; simulation="));
  // The key names the chain: another start density of the first point is
  // another last point.
  app::PressureSweepSettings other = tiny_chain();
  other.frictions[0].start_densities = {0.78};
  EXPECT_NE(app::point_key(app::pressure_sweep(other, 0.0)[2]), app::point_key(pts[2]));
  // Replica r continues replica r.
  const app::ShearPoint r2 = app::replica_of(pts[2], 2);
  EXPECT_EQ(r2.seed, pts[2].seed + 2);
  EXPECT_EQ(r2.start_from->seed, pts[1].seed + 2);
  EXPECT_EQ(r2.start_from->start_from->seed, pts[0].seed + 2);
  EXPECT_EQ(app::point_key(*r2.start_from), app::point_key(app::replica_of(pts[1], 2)));
}

TEST(PressureContinuation, StudyGivesOneStartPerPackingStart) {
  const std::string dir = testing::TempDir() + "/continuation_study";
  std::filesystem::create_directories(dir);
  int files = 0;  // a new file each time: studies are read once per path
  auto study = [&](const std::string& starts) {
    const std::string f = dir + "/s" + std::to_string(++files) + ".toml";
    FILE* out = std::fopen(f.c_str(), "w");
    std::fprintf(out,
                 "extends = \"%s/quick.toml\"\n[pressure_sweep]\ncontinue_below_I = 0.03\n[[friction]]\nmu = 0\n"
                 "inertial_numbers = [0.1, 0.05, 0.02, 0.01]\nstart_densities = [%s]\n",
                 app::studies_dir().c_str(), starts.c_str());
    std::fclose(out);
    return f;
  };
  EXPECT_EQ(app::load_study(study("0.80, 0.81")).frictions[0].start_densities.size(), 2u);
  try {
    app::load_study(study("0.80, 0.81, 0.82, 0.83"));
    ADD_FAILURE() << "four starts for two packing starts were accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("that starts from a packing (2; the others continue"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(PressureContinuation, ContinuedRunStartsWhereItsPredecessorEndedAndIsCachedOnce) {
  const std::vector<app::ShearPoint> all = app::pressure_sweep(tiny_chain(), 0.0);
  const std::vector<app::ShearPoint> pts(all.begin(), all.begin() + 2);
  app::SweepOptions opt;
  opt.cache_dir = testing::TempDir() + "/continuation_cache";
  std::filesystem::remove_all(opt.cache_dir);
  opt.quiet = true;
  opt.threads = 2;
  const app::SweepOutcome o = app::run_sweep(pts, opt, 2);
  ASSERT_TRUE(o.failed[0].empty() && o.failed[1].empty()) << o.failed[0] << o.failed[1];
  EXPECT_EQ(o.computed, 4);  // each replica of each point once, though point 1 needs point 0 first
  const app::SweepOutcome again = app::run_sweep(pts, opt, 2);
  EXPECT_EQ(again.cached, 4);
  EXPECT_EQ(again.results[1].steady.at("nu").mean, o.results[1].steady.at("nu").mean);

  // Replica 1 of point 1, by hand: replica 1 of point 0 (from the cache), then a run from its final configuration.
  app::ShearPointResult first, second;
  EXPECT_TRUE(app::run_or_load_point(app::replica_of(pts[0], 1), opt.cache_dir, true, first));
  EXPECT_TRUE(app::run_or_load_point(app::replica_of(pts[1], 1), opt.cache_dir, true, second));
  ASSERT_FALSE(first.snapshots.empty());
  app::RunControl ctl;
  ctl.start = &first.snapshots.back();
  const app::ShearPointResult by_hand = app::run_shear_point(app::replica_of(pts[1], 1), "by hand", true, ctl);
  for (const auto& [name, m] : by_hand.steady) EXPECT_EQ(second.steady.at(name).mean, m.mean) << name;
  // The volume is held at the start: the first row's packing fraction is that of the predecessor's final configuration.
  const app::Snapshot& end = first.snapshots.back();
  double grains = 0;
  for (double r : end.grains.r) grains += std::numbers::pi * r * r;
  EXPECT_NEAR(by_hand.series.nu.front(), grains / end.cell.area(), 1e-12);
  EXPECT_GT(std::abs(by_hand.series.nu.front() - pts[1].nu), 1e-3);  // not a packing at the chain's start density
  EXPECT_TRUE(second.point.start_from);          // a point read back knows its start
  // Keeping the final configuration changes a predecessor's key, not its values.
  app::ShearPoint plain = app::replica_of(pts[0], 1);
  plain.snapshots = 0;
  const app::ShearPointResult without = app::run_shear_point(plain, "no snapshot", true);
  for (const auto& [name, m] : without.steady) EXPECT_EQ(first.steady.at(name).mean, m.mean) << name;
  std::filesystem::remove_all(opt.cache_dir);
}

TEST(PressureContinuation, BadContinuationsAreRefused) {
  const std::vector<app::ShearPoint> pts = app::pressure_sweep(tiny_chain(), 0.0);
  EXPECT_THROW(app::run_shear_point(pts[1], "no start", true), Error);  // the store gives the start
  app::ShearPoint fixed = pts[1];
  fixed.shear.pressure = 0;  // fixed volume: the start would set the density
  app::Snapshot s;
  app::RunControl ctl;
  ctl.start = &s;
  EXPECT_THROW(app::run_shear_point(fixed, "fixed volume", true, ctl), Error);
  app::ShearPoint no_snapshot = pts[1];
  app::ShearPoint from = *pts[1].start_from;
  from.snapshots = 0;
  no_snapshot.start_from = std::make_shared<const app::ShearPoint>(from);
  EXPECT_THROW(app::run_shear_point(no_snapshot, "no snapshot", true, ctl), Error);
}
