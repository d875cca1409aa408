// The incline point file: a full InclineResult goes to disk and comes back
// bit-exact (so figures 2 and 8 drawn from a cached point write the bytes
// of a computed one), and a point is computed once and then read back.
#include <gtest/gtest.h>

#include <filesystem>

#include "store/incline_record.hpp"
#include "base/error.hpp"
#include "core/material.hpp"
#include "test_files.hpp"

namespace app = cdrheo::app;
namespace fs = std::filesystem;

namespace {

using cdrheo::test_files::slurp;

fs::path fresh_dir(const std::string& name) { return cdrheo::test_files::fresh_temp_dir("incline-store-" + name); }

// Every field set, to values no default could match.
app::InclineResult synthetic_steady() {
  app::InclineResult r;
  r.point.incline.theta_deg = 13.5;
  r.pile.n_mobile = 7;
  r.pile.n_fixed = 2;
  r.pile.Lx = 2.8;
  r.pile.column_height = 9.25;
  r.pile.insert_mean_y = 4.125;
  r.pile.settle_time = 31.5;
  r.pile.settle_steps = 3937;
  r.pile.ke_final = 3.5e-7;
  r.pile.height = 6.0625;
  r.pile.max_overlap = 1.5e-5;
  r.status = app::FlowStatus::steady;
  r.message = "steady, with a comma, in the message";
  r.t_steady = 48.5;
  r.plateau = {true, 1.1, 1.2, 0.3, 0.31, 0.01, 0.02, 0.05, 0.1};
  r.drift = {false, 2.1, 2.2, 0.4, 0.41, -0.03, 0.04, 0.06, 0.12};
  r.accel_fraction = 0.0125;
  auto& S = r.series;
  S.t = {0.5, 1.0, 1.5};
  S.flow_rate = {0.1, 0.2, 0.3};
  S.ke = {1e-2, 2e-2, 3e-2};
  S.sweeps_mean = {10.5, 11.5, 12.5};
  S.sweeps_max = {20, 21, 22};
  S.capped = {0, 1, 0};
  S.max_overlap = {1e-6, 2e-6, 3e-6};
  S.contacts = {9, 10, 11};
  S.rebuild_every = {4, 5, 6};
  S.averaging = {0, 1, 1};
  auto& P = r.profiles.value;
  const std::size_t n = 4;
  double v = 0.1;
  auto fill = [&] {
    std::vector<double> x(n);
    for (double& e : x) e = (v += 0.37);
    return x;
  };
  P.y = fill();
  for (auto* c : {&P.nu, &P.count, &P.ux, &P.T, &P.gd, &P.sxx, &P.sxy, &P.syx, &P.syy, &P.sxx_kin, &P.syy_kin,
                  &P.sxy_kin, &P.p, &P.sigma, &P.N1, &P.M})
    *c = fill();
  for (const char* k : {"gd_over_sqrtT", "sigma_over_p", "T_over_p", "p_weight", "sigma_weight"})
    r.profiles.col[k] = fill();
  for (const char* k : {"nu", "ux", "T", "gd", "gd_over_sqrtT", "sigma_over_p", "T_over_p", "N1", "p", "sigma", "syy"})
    r.profiles.err[k] = fill();
  r.y_surface = 5.5;
  r.bulk_lo = 1.25;
  r.bulk_hi = 3.75;
  r.bulk_slabs = {1, 2};
  r.bulk["nu"] = {0.8125, 0.0005, 40, 2};
  r.bulk["sigma_over_p"] = {0.21875, 0.003, 40, 4};
  r.bulk_blocks["nu"] = {0.8, 0.825};
  r.bulk_blocks["sigma_over_p"] = {0.25, 0.1875, 0.21875};
  r.T_slope = -0.0625;
  r.T_intercept = 0.5;
  r.T_fit_rms = 0.001;
  r.steps = 123456;
  r.blocks = 40;
  r.capped_fraction = 0.002;
  r.max_overlap_over_D = 3e-4;
  r.max_step_over_skin = 0.07;
  r.max_shear_step = 1.1e-3;
  r.rebuild_every = 6.5;
  r.sweeps_mean = 33.25;
  r.snapshot.resize(3);
  for (std::size_t k = 0; k < 3; ++k) {
    r.snapshot.x[k] = 0.5 + k;
    r.snapshot.y[k] = 0.25 * k;
    r.snapshot.vx[k] = 0.125 * k;
    r.snapshot.vy[k] = -0.0625 * k;
    r.snapshot.w[k] = 0.03125 * k;
    r.snapshot.r[k] = 0.6 + 0.1 * k;
    r.snapshot.id[k] = static_cast<std::uint32_t>(2 - k);
  }
  cdrheo::set_mass_and_inertia(r.snapshot);
  r.snapshot.inv_m[0] = r.snapshot.inv_I[0] = 0.0;  // a base grain
  r.snapshot_time = 61.5;
  return r;
}

void expect_same_verdict(const app::PlateauDetector::Verdict& a, const app::PlateauDetector::Verdict& b) {
  EXPECT_EQ(a.steady, b.steady);
  for (auto m : {&app::PlateauDetector::Verdict::q_a, &app::PlateauDetector::Verdict::q_b,
                 &app::PlateauDetector::Verdict::ke_a, &app::PlateauDetector::Verdict::ke_b,
                 &app::PlateauDetector::Verdict::q_change, &app::PlateauDetector::Verdict::ke_change,
                 &app::PlateauDetector::Verdict::q_allowed, &app::PlateauDetector::Verdict::ke_allowed})
    EXPECT_EQ(a.*m, b.*m);
}

// What write_incline_point does not write, field by field; the rest through
// the bytes of write_incline_point.
void expect_same_result(const app::InclineResult& a, const app::InclineResult& b, const fs::path& dir) {
  for (const auto& [name, r] : {std::pair{"a.h5", &a}, {"b.h5", &b}}) {
    cdrheo::io::H5Writer h5((dir / name).string());
    app::write_incline_point(h5, "/", *r);
    h5.commit();
  }
  EXPECT_EQ(slurp((dir / "a.h5").string()), slurp((dir / "b.h5").string()));
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  expect_same_verdict(a.plateau, b.plateau);
  expect_same_verdict(a.drift, b.drift);
  EXPECT_EQ(a.y_surface, b.y_surface);
  EXPECT_EQ(a.bulk_lo, b.bulk_lo);
  EXPECT_EQ(a.bulk_hi, b.bulk_hi);
  EXPECT_EQ(a.bulk_slabs, b.bulk_slabs);
  EXPECT_EQ(a.blocks, b.blocks);
  EXPECT_EQ(a.T_slope, b.T_slope);
  EXPECT_EQ(a.T_intercept, b.T_intercept);
  EXPECT_EQ(a.T_fit_rms, b.T_fit_rms);
  EXPECT_EQ(a.snapshot_time, b.snapshot_time);
  EXPECT_EQ(a.profiles.col, b.profiles.col);
  EXPECT_EQ(a.profiles.err, b.profiles.err);
  ASSERT_EQ(a.bulk.size(), b.bulk.size());
  for (const auto& [k, m] : a.bulk) {
    EXPECT_EQ(m.mean, b.bulk.at(k).mean) << k;
    EXPECT_EQ(m.error, b.bulk.at(k).error) << k;
    EXPECT_EQ(m.n, b.bulk.at(k).n) << k;
    EXPECT_EQ(m.block_size, b.bulk.at(k).block_size) << k;
    EXPECT_EQ(a.bulk_blocks.at(k), b.bulk_blocks.at(k)) << k;
  }
  const cdrheo::Grains &g = a.snapshot, &h = b.snapshot;
  EXPECT_EQ(g.x, h.x);
  EXPECT_EQ(g.y, h.y);
  EXPECT_EQ(g.vx, h.vx);
  EXPECT_EQ(g.vy, h.vy);
  EXPECT_EQ(g.w, h.w);
  EXPECT_EQ(g.r, h.r);
  EXPECT_EQ(g.m, h.m);
  EXPECT_EQ(g.inv_m, h.inv_m);
  EXPECT_EQ(g.inv_I, h.inv_I);
  EXPECT_EQ(g.id, h.id);
}

}  // namespace

TEST(InclineStore, FullResultRoundTripsBitExact) {
  const fs::path dir = fresh_dir("roundtrip");
  const app::InclineResult r = synthetic_steady();
  const std::string file = (dir / "point.h5").string();
  app::save_incline_result(file, r);
  const app::InclineResult back = app::load_incline_result(file, r.point);
  EXPECT_TRUE(back.from_cache);
  expect_same_result(r, back, dir);
  // A flow that is not steady has no profiles, bulk or bulk slabs.
  app::InclineResult stopped = synthetic_steady();
  stopped.status = app::FlowStatus::stopped;
  stopped.profiles = {};
  stopped.bulk.clear();
  stopped.bulk_blocks.clear();
  stopped.bulk_slabs.clear();
  app::save_incline_result(file, stopped);
  const app::InclineResult back2 = app::load_incline_result(file, stopped.point);
  EXPECT_TRUE(back2.profiles.value.y.empty());
  EXPECT_TRUE(back2.bulk.empty());
  expect_same_result(stopped, back2, dir);
  fs::remove_all(dir);
}

TEST(InclineStore, NotAnInclinePointFileIsAnError) {
  const fs::path dir = fresh_dir("bad");
  const std::string file = (dir / "other.h5").string();
  {
    cdrheo::io::H5Writer h5(file);
    h5.attr("/", "cache_key", "something else");
    h5.commit();
  }
  EXPECT_THROW(app::load_incline_result(file, app::InclinePoint{}), cdrheo::Error);
  fs::remove_all(dir);
}

// A real (small, stopping) point: computed once, then read back; the
// figures' HDF5 layout of both is the same bytes.
TEST(InclineStore, PointIsComputedOnceThenReadBack) {
  const fs::path dir = fresh_dir("cache");
  app::InclinePoint pt;
  pt.pile.Lx_D = 6;
  pt.pile.H_D = 6;
  pt.incline.theta_deg = 3;
  pt.bulk_margin_D = 1;
  pt.t_min = 5;
  pt.t_avg = 20;
  pt.t_max = 40;
  bool cached = true;
  std::string file;
  const auto first = app::run_or_load_incline_result(pt, dir.string(), true, &cached, &file);
  EXPECT_FALSE(cached);
  EXPECT_EQ(first.status, app::FlowStatus::stopped) << first.message;
  EXPECT_GT(first.snapshot.size(), 0u);
  const auto again = app::run_or_load_incline_result(pt, dir.string(), true, &cached);
  EXPECT_TRUE(cached);
  expect_same_result(first, again, dir);
  pt.t_avg = 21;  // another input, another file
  std::string other;
  app::run_or_load_incline_result(pt, dir.string(), true, &cached, &other);
  EXPECT_FALSE(cached);
  EXPECT_NE(other, file);
  fs::remove_all(dir);
}
