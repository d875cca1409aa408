// The incline angle sweep: its cache (a point is read back bit-identically,
// not recomputed), its independence of the thread count, the distance of a
// point from a curve in error bars (figure 9), and bad angle lists.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "figkit/angle_sweep_output.hpp"
#include "study/angle_sweeps.hpp"
#include "study/presets.hpp"
#include "analysis/curve_distance.hpp"
#include "store/incline_sweep.hpp"
#include "base/error.hpp"
#include "io/table.hpp"
#include "test_files.hpp"

namespace app = cdrheo::app;
namespace fs = std::filesystem;

namespace {

using cdrheo::test_files::slurp;

fs::path fresh_dir(const std::string& name) { return cdrheo::test_files::fresh_temp_dir("incline-sweep-" + name); }

// Small piles well below repose (they stop within a few time units): cheap
// points that still go through deposition, tilt and the verdict.
app::InclineSweepSettings small_sweep(const fs::path& cache, unsigned threads) {
  app::InclineSweepSettings s;
  app::apply_incline_sweep_preset(app::load_study(app::studies_dir() + "/quick.toml"), s, "");
  s.base.pile.Lx_D = 6;
  s.base.pile.H_D = 6;
  s.base.bulk_margin_D = 1;
  s.base.t_min = 5;
  s.base.t_avg = 20;
  s.base.t_max = 40;
  s.frictions = {{0.0, {3}}, {0.4, {5}}};
  s.cache_dir = cache.string();
  s.threads = threads;
  s.quiet = true;
  return s;
}

void expect_same(const app::InclineSweepPoint& a, const app::InclineSweepPoint& b) {
  EXPECT_EQ(a.theta_deg, b.theta_deg);
  EXPECT_EQ(a.mu, b.mu);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.t_steady, b.t_steady);
  EXPECT_EQ(a.accel_fraction, b.accel_fraction);
  EXPECT_EQ(a.n_mobile, b.n_mobile);
  EXPECT_EQ(a.sweeps_mean, b.sweeps_mean);
  EXPECT_EQ(a.bulk.size(), b.bulk.size());
  for (const auto& [k, v] : a.bulk) {
    EXPECT_EQ(v.mean, b.bulk.at(k).mean) << k;
    EXPECT_EQ(v.error, b.bulk.at(k).error) << k;
  }
}

}  // namespace

// Frictionless and frictional piles at 3 and 5 degrees, far below the
// lowest steady angles (about 8 and 20 degrees), come to rest and are
// reported as stopped, without bulk values; the sweep states no steady range.
TEST(InclineSweep, PilesBelowReposeAreReportedStopped) {
  const fs::path dir = fresh_dir("stop");
  const auto s = small_sweep(dir, 1);
  for (double mu : {0.0, 0.4}) {
    const auto o = app::run_incline_sweep(s, mu);
    ASSERT_EQ(o.points.size(), 1u);
    EXPECT_EQ(o.points[0].status, app::FlowStatus::stopped) << o.points[0].message;
    EXPECT_TRUE(o.points[0].bulk.empty());
    EXPECT_FALSE(o.points[0].steady());
    EXPECT_TRUE(o.steady_points().empty());
    EXPECT_TRUE(std::isnan(o.lowest_steady_deg()));
  }
  fs::remove_all(dir);
}

// Second run reads every point back (same summary, nothing recomputed); one
// and two threads write the same bytes.
TEST(InclineSweep, CachedAndThreadCountIndependent) {
  const fs::path a = fresh_dir("a"), b = fresh_dir("b");
  auto s1 = small_sweep(a, 1), s2 = small_sweep(b, 2);
  const auto pts = [&] {
    auto p = app::angle_sweep(s1, 0.0);
    const auto f = app::angle_sweep(s1, 0.4);
    p.insert(p.end(), f.begin(), f.end());
    return p;
  }();
  const auto first = app::run_incline_points(pts, {s1.cache_dir, s1.threads, s1.quiet, "t"});
  EXPECT_EQ(first.computed, 2);
  const auto again = app::run_incline_points(pts, {s1.cache_dir, s1.threads, s1.quiet, "t"});
  EXPECT_EQ(again.cached, 2);
  EXPECT_EQ(again.computed, 0);
  const auto two = app::run_incline_points(pts, {s2.cache_dir, s2.threads, s2.quiet, "t"});
  ASSERT_EQ(two.points.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    expect_same(first.points[k], again.points[k]);
    expect_same(first.points[k], two.points[k]);
    EXPECT_EQ(slurp(first.points[k].cache_file), slurp(two.points[k].cache_file));
  }
  // Another input is another file.
  s1.base.t_avg = 24;
  EXPECT_NE(app::run_incline_points(app::angle_sweep(s1, 0.0), {s1.cache_dir, s1.threads, s1.quiet, "t"}).points[0].cache_file,
            first.points[0].cache_file);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(InclineSweep, BadAngleListsAreErrors) {
  app::CommonOptions common;
  for (const char* bad : {"abc", "12,", "12;14", "0", "90", "nan", "-5", "12x"}) {
    app::InclineSweepSettings s;
    app::apply_incline_sweep_preset(app::load_study(app::studies_dir() + "/quick.toml"), s, "");
    s.thetas_mu0_text = bad;
    s.given.thetas_mu0 = true;
    EXPECT_THROW(app::finish_incline_sweep_options(common, s), cdrheo::Error) << bad;
  }
  app::InclineSweepSettings s;
  app::apply_incline_sweep_preset(app::load_study(app::studies_dir() + "/quick.toml"), s, "");
  s.thetas_mu0_text = "8, 12,16";
  s.given.thetas_mu0 = true;
  app::finish_incline_sweep_options(common, s);
  EXPECT_EQ(app::find_friction(s.frictions, 0.0)->values, (std::vector<double>{8, 12, 16}));
}

// A steady flow whose solver hit the sweep cap on 1.5% of the steps (as the
// paper preset's 16 deg, mu = 0.4 pile did) or whose overlaps grew keeps its
// bulk values in the table but is not steady for the figures: the shear
// sweeps' rule (run/solver_trust.hpp).
TEST(InclineSweep, UntrustedSteadyFlowIsKeptButNotCompared) {
  auto steady_point = [](double theta, double capped, double overlap) {
    app::InclineSweepPoint p;
    p.theta_deg = theta;
    p.status = app::FlowStatus::steady;
    p.message = "steady";
    for (const auto& q : app::incline_sweep_quantities()) p.bulk[q] = {0.5, 0.01, 100, 10};
    p.capped_fraction = capped;
    p.max_overlap_over_D = overlap;
    return p;
  };
  app::InclineSweepOutcome o;
  o.points = {steady_point(16, 0.015, 1e-5), steady_point(18, 0.009, 1e-5), steady_point(20, 0.0, 2e-3)};
  EXPECT_TRUE(o.points[0].has_bulk());
  EXPECT_FALSE(o.points[0].steady());
  EXPECT_NE(o.points[0].distrust_reason().find("sweep cap"), std::string::npos);
  EXPECT_TRUE(o.points[1].steady()) << "0.9% at the cap is below the 1% limit";
  EXPECT_FALSE(o.points[2].steady());
  EXPECT_NE(o.points[2].distrust_reason().find("overlaps"), std::string::npos);
  EXPECT_EQ(o.steady_points(), (std::vector<std::size_t>{1}));
  EXPECT_EQ(o.lowest_steady_deg(), 18.0);
  EXPECT_EQ(o.highest_steady_deg(), 18.0);

  const fs::path d = fresh_dir("trust");
  fs::create_directories(d);
  const std::string path = (d / "sweep.dat").string();
  app::write_incline_sweep_table(path, o, {});
  const auto t = cdrheo::io::read_table(path);
  EXPECT_EQ(t.column("steady"), (std::vector<double>{0, 1, 0}));
  EXPECT_EQ(t.column("trusted"), (std::vector<double>{0, 1, 0}));
  EXPECT_EQ(t.column("sigma_over_p"), (std::vector<double>{0.5, 0.5, 0.5}));
  EXPECT_NE(slurp(path).find("theta=16 mu=0 H=0 steady: steady [not trusted: 1.5% of steps hit the sweep cap]"),
            std::string::npos)
      << slurp(path);
  fs::remove_all(d);
}

TEST(CurveDistance, LinearCurveAndErrorsInQuadrature) {
  app::Curve c{{0.6, 0.7, 0.8}, {1.0, 2.0, 4.0}, {0.3, 0.4, 0.0}};
  // Midway in the second segment: curve 3, error sqrt(0.25*0.16 + 0) = 0.2,
  // slope 20; with value error 0.1 and nu error 0.01 (slope term 0.2):
  auto d = app::distance_to_curve(c, 0.75, 0.01, 3.6, 0.1, 0.01);
  EXPECT_FALSE(d.extrapolated);
  EXPECT_FALSE(d.outside);
  EXPECT_NEAR(d.curve, 3.0, 1e-12);
  EXPECT_NEAR(d.curve_err, 0.2, 1e-12);
  EXPECT_NEAR(d.slope, 20.0, 1e-9);
  EXPECT_NEAR(d.combined_err, 0.3, 1e-12);
  EXPECT_NEAR(d.z, 2.0, 1e-9);
  // On a node: that node's value and error.
  d = app::distance_to_curve(c, 0.6, 0.0, 1.0, 0.4, 0.01);
  EXPECT_NEAR(d.curve, 1.0, 1e-12);
  EXPECT_NEAR(d.combined_err, 0.5, 1e-12);
  EXPECT_NEAR(d.z, 0.0, 1e-12);
  // Just beyond the end: the end segment extrapolated, flagged.
  d = app::distance_to_curve(c, 0.805, 0.0, 4.1, 0.1, 0.01);
  EXPECT_TRUE(d.extrapolated);
  EXPECT_NEAR(d.curve, 4.1, 1e-9);
  // Farther: not compared.
  d = app::distance_to_curve(c, 0.83, 0.0, 5.0, 0.1, 0.01);
  EXPECT_TRUE(d.outside);
  EXPECT_TRUE(std::isnan(d.z));
  EXPECT_THROW(app::distance_to_curve(app::Curve{{0.6}, {1.0}, {0.1}}, 0.6, 0, 1, 0.1, 0.01), cdrheo::Error);
}
