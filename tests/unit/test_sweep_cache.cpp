// Sweep points on disk: an unchanged point is a cache hit that reproduces
// the same values, a changed input is not, and the same inputs computed
// twice give identical bytes (no timestamps, deterministic run).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "store/point_cache.hpp"
#include "store/shear_record.hpp"
#include "store/shear_sweep.hpp"
#include "test_files.hpp"

using namespace cdrheo;
namespace fs = std::filesystem;

namespace {

using cdrheo::test_files::slurp;

app::ShearPoint tiny_point() {
  app::ShearPoint pt;
  pt.n = 64;
  pt.nu = 0.75;
  pt.strain = 0.2;
  pt.avg_from = 0.05;
  pt.snapshots = 2;
  return pt;
}

fs::path fresh_dir(const char* name) { return cdrheo::test_files::fresh_temp_dir(std::string("cache-") + name); }

}  // namespace

TEST(SweepCache, UnchangedPointIsAHitWithTheSameBytes) {
  const fs::path dir = fresh_dir("hit");
  const app::ShearPoint pt = tiny_point();
  app::ShearPointResult first, second;
  EXPECT_FALSE(app::run_or_load_point(pt, dir.string(), true, first));
  const std::string file = app::point_file(dir.string(), pt);
  const std::string bytes = slurp(file);
  const auto mtime = fs::last_write_time(file);
  EXPECT_TRUE(app::run_or_load_point(pt, dir.string(), true, second));
  EXPECT_EQ(slurp(file), bytes);
  EXPECT_EQ(fs::last_write_time(file), mtime);  // not rewritten
  for (const auto& [name, me] : first.steady) {
    EXPECT_EQ(second.steady.at(name).mean, me.mean) << name;
    EXPECT_EQ(second.steady.at(name).error, me.error) << name;
  }
  ASSERT_EQ(second.snapshots.size(), 2u);
  EXPECT_EQ(second.snapshots.back().grains.x, first.snapshots.back().grains.x);
  EXPECT_EQ(second.snapshots.back().cell.offset(), first.snapshots.back().cell.offset());
  EXPECT_EQ(second.series.p, first.series.p);
  fs::remove_all(dir);
}

TEST(SweepCache, ChangedInputIsRecomputed) {
  const fs::path dir = fresh_dir("miss");
  app::ShearPoint pt = tiny_point();
  app::ShearPointResult r;
  EXPECT_FALSE(app::run_or_load_point(pt, dir.string(), true, r));
  pt.shear.tol *= 0.5;
  EXPECT_NE(app::point_file(dir.string(), pt), app::point_file(dir.string(), tiny_point()));
  EXPECT_FALSE(app::run_or_load_point(pt, dir.string(), true, r));
  // A file whose stored key differs (renamed onto the other's name) is not taken.
  fs::copy_file(app::point_file(dir.string(), pt), app::point_file(dir.string(), tiny_point()),
                fs::copy_options::overwrite_existing);
  EXPECT_FALSE(app::load_cached(app::point_file(dir.string(), tiny_point()), tiny_point()).has_value());
  fs::remove_all(dir);
}

TEST(SweepCache, SameInputsGiveIdenticalBytes) {
  const fs::path a = fresh_dir("a"), b = fresh_dir("b");
  const app::ShearPoint pt = tiny_point();
  app::ShearPointResult r;
  app::run_or_load_point(pt, a.string(), true, r);
  app::run_or_load_point(pt, b.string(), true, r);
  EXPECT_EQ(slurp(app::point_file(a.string(), pt)), slurp(app::point_file(b.string(), pt)));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(SweepCache, CorruptFileIsRecomputedNotTrusted) {
  const fs::path dir = fresh_dir("corrupt");
  const app::ShearPoint pt = tiny_point();
  { std::ofstream(app::point_file(dir.string(), pt)) << "not an HDF5 file"; }
  testing::internal::CaptureStderr();
  app::ShearPointResult r;
  EXPECT_FALSE(app::run_or_load_point(pt, dir.string(), true, r));
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("warning"), std::string::npos);
  EXPECT_TRUE(app::load_cached(app::point_file(dir.string(), pt), pt).has_value());
  fs::remove_all(dir);
}

TEST(SweepCache, ParallelSweepEqualsSerial) {
  const fs::path a = fresh_dir("serial"), b = fresh_dir("parallel");
  std::vector<app::ShearPoint> pts;
  for (double nu : {0.70, 0.75, 0.78}) {
    app::ShearPoint p = tiny_point();
    p.nu = nu;
    pts.push_back(p);
  }
  app::SweepOptions so;
  so.quiet = true;
  so.cache_dir = a.string();
  so.threads = 1;
  const auto s1 = app::run_sweep(pts, so);
  so.cache_dir = b.string();
  so.threads = 2;
  const auto s2 = app::run_sweep(pts, so);
  for (std::size_t k = 0; k < pts.size(); ++k)
    EXPECT_EQ(slurp(app::point_file(a.string(), pts[k])), slurp(app::point_file(b.string(), pts[k])));
  EXPECT_EQ(s1.computed, 3);
  EXPECT_EQ(s2.computed, 3);
  fs::remove_all(a);
  fs::remove_all(b);
}

// Two callers that need the same point (two drivers run at once) compute it
// once: the second waits on the point's lock file, then reads the first one's
// result. (flock locks belong to open file descriptions, so two threads with
// their own descriptors exclude each other exactly as two processes do.)
TEST(SweepCache, SecondCallerWaitsForTheFirstInsteadOfComputingAgain) {
  const fs::path dir = fresh_dir("lock");
  const std::string path = (dir / "point.h5").string(), key = "test point v1";
  std::atomic<int> computes{0}, loads{0};
  std::atomic<bool> computing{false};
  auto call = [&] {
    return app::load_or_compute(
        path, key, [&] { ++loads; },
        [&] {
          ++computes;
          computing = true;
          std::this_thread::sleep_for(std::chrono::milliseconds(300));
        },
        [&] {
          io::H5Writer h5(path);
          h5.attr("/", "cache_key", key);
          h5.commit();
        });
  };
  bool first_cached = true;
  std::thread first([&] { first_cached = call(); });
  while (!computing) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const bool second_cached = call();  // starts while the first is still computing
  first.join();
  EXPECT_FALSE(first_cached);
  EXPECT_TRUE(second_cached);
  EXPECT_EQ(computes.load(), 1);
  EXPECT_EQ(loads.load(), 1);
  fs::remove_all(dir);
}
