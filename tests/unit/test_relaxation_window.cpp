// The steady window in energy relaxation strains (run/relaxation_window.hpp):
// s_E of a known series, the window rule by hand, and a dilute run that
// lengthens itself, keeps its snapshots in the last stretch and resumes from
// a checkpoint taken during an extension bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "run/relaxation_window.hpp"
#include "run/shear_point.hpp"

using namespace cdrheo;
namespace fs = std::filesystem;

namespace {

// Rows at strains 0.1, 0.2, ..., 1.0 with T = 2 and sigma = 0.5, except a
// row outside [0.3, 0.6] that must not count.
ShearSeries known_series() {
  ShearSeries s;
  for (int k = 1; k <= 10; ++k) {
    s.strain.push_back(0.1 * k);
    s.T.push_back(k == 9 ? 100.0 : 2.0);
    s.sigma.push_back(0.5);
  }
  return s;
}

app::ShearPoint rule(double transient, double window, double max_strain) {
  app::ShearPoint pt;
  pt.nu = 0.6;
  pt.strain = 0.4;
  pt.avg_from = 0.1;
  pt.transient_relaxations = transient;
  pt.window_relaxations = window;
  pt.max_strain = max_strain;
  return pt;
}

}  // namespace

TEST(RelaxationWindow, EnergyRelaxationStrainOfAKnownSeries) {
  // rho T / sigma = (4 nu / pi) * 2 / 0.5.
  EXPECT_DOUBLE_EQ(app::energy_relaxation_strain(known_series(), 0.6, 0.3, 0.6), 4 * 0.6 / std::numbers::pi * 4);
  EXPECT_THROW(app::energy_relaxation_strain(known_series(), 0.6, 2.0, 3.0), Error);
}

TEST(RelaxationWindow, TheRuleByHand) {
  const ShearSeries s = known_series();
  const double sE = 4 * 0.6 / std::numbers::pi * 4;  // over [0.1, 0.4]: 3.0558
  const app::ShearWindow now{0.1, 0.4};
  // Off: the fixed window.
  EXPECT_EQ(app::next_window(rule(0, 0, 0), s, now), now);
  // Start at 0.05 s_E (later than 0.1), end 0.2 s_E after it.
  // The end is on the grid of series rows (10 steps of 1e-3: 0.01).
  const app::ShearWindow a = app::next_window(rule(0.05, 0.2, 10), s, now);
  EXPECT_DOUBLE_EQ(a.from, 0.05 * sE);
  EXPECT_NEAR(a.to, std::ceil(100 * 0.25 * sE) / 100, 1e-12);
  EXPECT_FALSE(a.short_of_target);
  // A window that is long enough already only moves its start.
  const app::ShearWindow b = app::next_window(rule(0.05, 0.01, 10), s, now);
  EXPECT_DOUBLE_EQ(b.from, 0.05 * sE);
  EXPECT_DOUBLE_EQ(b.to, 0.4);
  // An extension goes at least 25% beyond the run's end.
  const app::ShearWindow c = app::next_window(rule(0, 0.1, 10), s, now);
  EXPECT_NEAR(c.to, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(c.from, 0.1);
  // max_strain first: cut there, the start kept in the run's second half, short.
  const app::ShearWindow d = app::next_window(rule(0.5, 1.0, 2.0), s, now);
  EXPECT_NEAR(d.to, 2.0, 1e-12);
  EXPECT_NEAR(d.from, 0.5 * (0.1 + 2.0), 1e-12);
  EXPECT_TRUE(d.short_of_target);
  EXPECT_EQ(app::next_window(rule(0.5, 1.0, 2.0), s, d), d);  // a short window is final
  // Cut at max_strain, the start still never moves back (0.7, not 0.55).
  const app::ShearWindow e = app::next_window(rule(0.5, 1.0, 1.0), s, app::ShearWindow{0.7, 0.8});
  EXPECT_NEAR(e.to, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.from, 0.7);
  EXPECT_TRUE(e.short_of_target);
}

TEST(RelaxationWindow, ARunLengthensItselfAndResumesBitIdentically) {
  app::ShearPoint pt;
  pt.n = 100;
  pt.nu = 0.6;
  pt.strain = 0.5;
  pt.avg_from = 0.1;
  pt.snapshots = 3;
  pt.transient_relaxations = 2;
  pt.window_relaxations = 5;
  pt.max_strain = 30;
  const app::ShearPointResult whole = app::run_shear_point(pt, "whole", true);
  const double sE = whole.relaxation_strain;
  EXPECT_GT(whole.window_to, pt.strain);  // s_E ~ 0.5 at nu = 0.6: the run went on
  EXPECT_FALSE(whole.window_short);
  EXPECT_GE(whole.window_from, 2 * sE);
  EXPECT_GE(whole.window_to - whole.window_from, 5 * sE);
  EXPECT_EQ(whole.steps, std::llround(whole.window_to / pt.shear.dstrain));
  EXPECT_EQ(whole.series.strain.back(), whole.window_to);
  ASSERT_EQ(whole.snapshots.size(), 3u);
  EXPECT_NEAR(whole.snapshots.back().strain, whole.window_to, 1e-9);
  EXPECT_GT(whole.snapshots.front().strain, pt.strain);  // the last stretch's, not the first's
  EXPECT_TRUE(app::distrust_reason(whole).empty());

  // Stopped in the middle of the last stretch and resumed: the same run.
  const fs::path dir = fs::temp_directory_path() / ("cdrheo-relax-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  app::RunControl ctl;
  ctl.checkpoint = (dir / "run.ckpt").string();
  ctl.stop_after_strain = whole.window_to - 0.1;
  EXPECT_THROW(app::run_shear_point(pt, "first part", true, ctl), app::Stopped);
  ctl.stop_after_strain = 1e300;
  const app::ShearPointResult resumed = app::run_shear_point(pt, "rest", true, ctl);
  EXPECT_EQ(resumed.series.T, whole.series.T);
  EXPECT_EQ(resumed.window_from, whole.window_from);
  EXPECT_EQ(resumed.window_to, whole.window_to);
  ASSERT_EQ(resumed.snapshots.size(), whole.snapshots.size());
  for (std::size_t k = 0; k < whole.snapshots.size(); ++k)
    EXPECT_EQ(resumed.snapshots[k].grains.x, whole.snapshots[k].grains.x);
  for (const auto& [name, me] : whole.steady) EXPECT_EQ(me.mean, resumed.steady.at(name).mean) << name;
  fs::remove_all(dir);

  // Capped: too small a maximum strain marks the point untrusted.
  pt.max_strain = 0.6;
  pt.snapshots = 0;
  const app::ShearPointResult capped = app::run_shear_point(pt, "capped", true);
  EXPECT_TRUE(capped.window_short);
  EXPECT_NEAR(capped.window_to, 0.6, 1e-12);
  EXPECT_NE(app::distrust_reason(capped).find("relaxation strains"), std::string::npos);
}
