// The non-affine analysis of figure 12 (analysis/nonaffine.hpp): the pooled
// reference value, the black sets and their overlaps on maps whose relation
// is known (one interval twice; the same displacement twice as large), the
// ballistic map against the map of the same displacement, the differences
// and margin of hand-made maps, and the mirror-frame self-check.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "analysis/nonaffine.hpp"
#include "base/error.hpp"
#include "core/material.hpp"
#include "scene/packing.hpp"

namespace app = cdrheo::app;

namespace {

constexpr std::size_t kN = 100;

app::Snapshot packed(std::uint64_t seed) {
  cdrheo::Packing pk = cdrheo::make_packing(kN, 0.8, cdrheo::Material{}, seed);
  return {0.0, pk.cell, pk.grains};
}

// x -> x + amplitude sin(y): not affine, so D^2 > 0, and D^2 grows as amplitude^2.
app::Snapshot waved(const app::Snapshot& s, double amplitude) {
  app::Snapshot w = s;
  for (std::size_t k = 0; k < kN; ++k) {
    w.grains.x[k] += amplitude * std::sin(s.grains.y[k]);
    w.cell.wrap(w.grains.x[k], w.grains.y[k]);
  }
  return w;
}

app::NonaffineSettings settings() {
  app::NonaffineSettings s;
  s.null_trials = 4;
  s.mean_diameter = cdrheo::Material{}.mean_diameter();
  return s;
}

std::size_t count(const std::vector<char>& v) {
  std::size_t n = 0;
  for (char c : v) n += c != 0;
  return n;
}

}  // namespace

TEST(Nonaffine, PooledThresholdLeavesExactlyKValuesAbove) {
  const std::vector<double> a = {1, 5, 3}, b = {4, 2, 6};
  EXPECT_EQ(app::pooled_threshold({&a, &b}, 0.5), 3.5);      // K = 3 of 6 4 5 3 2 1: midway of 4 and 3
  EXPECT_EQ(app::pooled_threshold({&a, &b}, 1.0 / 6), 5.5);  // K = 1
  EXPECT_EQ(app::pooled_threshold({&a}, 0.5), 2.0);          // K = round(1.5) = 2 of 5 3 1
  EXPECT_THROW(app::pooled_threshold({&a, &b}, 0.05), cdrheo::Error);  // K = 0
  EXPECT_THROW(app::pooled_threshold({&a, &b}, 1.0), cdrheo::Error);   // every value
  EXPECT_EQ(app::top_fraction({0.3, 0.1, 0.4, 0.2}, 0.5), (std::vector<char>{1, 0, 1, 0}));
}

// The same interval twice, pooled over both: every value appears twice, so
// K = 20 of the 200 pooled values leaves the top 10 of each map black, the
// same grains: overlap 10, ratio 10 x 100 / (10 x 10) = 10, Spearman 1.
TEST(Nonaffine, OneIntervalTwiceGivesTheSameBlackSet) {
  const app::Snapshot s0 = packed(3), s1 = waved(s0, 0.05);
  const auto c = app::compare_nonaffine_maps({{"a", &s0, &s1}, {"b", &s0, &s1}}, {0, 1}, settings(), 7);
  ASSERT_EQ(c.maps.size(), 2u);
  for (const auto& P : c.maps) {
    EXPECT_EQ(P.fraction, 0.1);
    EXPECT_EQ(count(P.black), 10u);
    EXPECT_EQ(P.clusters.members, 10u);
    EXPECT_EQ(P.earlier, &s0);
    for (std::size_t i = 0; i < kN; ++i) EXPECT_EQ(P.black[i] != 0, P.d2.d2[i] > c.d2_ref) << i;
  }
  EXPECT_EQ(c.overlap[0][1].both, 10u);
  EXPECT_DOUBLE_EQ(c.overlap[0][1].ratio, 10.0);
  EXPECT_EQ(c.own_quantile[0][1].both, 10u);
  EXPECT_DOUBLE_EQ(c.spearman[0][1], 1.0);
  EXPECT_FALSE(c.per_neighbour);
}

// Twice the displacement: D^2 four times larger. Pooled over the small map
// only, it has exactly its top 20% black, and the large map all of those and more.
TEST(Nonaffine, ReferencePooledOverOneMapCutsTheOthersAtTheSameValue) {
  const app::Snapshot s0 = packed(4), small = waved(s0, 0.02), large = waved(s0, 0.04);
  app::NonaffineSettings s = settings();
  s.black_fraction = 0.2;
  const auto c = app::compare_nonaffine_maps({{"small", &s0, &small}, {"large", &s0, &large}}, {0}, s, 1);
  for (std::size_t i = 0; i < kN; ++i)
    EXPECT_NEAR(c.maps[1].d2.d2[i], 4 * c.maps[0].d2.d2[i], 1e-9 * c.maps[1].d2.d2[i] + 1e-20);
  EXPECT_EQ(c.maps[0].fraction, 0.2);
  EXPECT_GT(c.maps[1].fraction, 0.3);
  EXPECT_EQ(c.overlap[0][1].both, 20u);  // the small map's black set lies inside the large one's
  EXPECT_EQ(c.own_quantile[0][1].both, 20u);  // each at its own top 20%: the same grains
  EXPECT_NEAR(c.spearman[0][1], 1.0, 1e-12);
}

TEST(Nonaffine, GrainWithoutAffineFitNamesTheMap) {
  const app::Snapshot s0 = packed(5), s1 = waved(s0, 0.05);
  app::NonaffineSettings s = settings();
  s.cutoff = 0.1;  // no neighbour within reach
  try {
    app::compare_nonaffine_maps({{"b", &s0, &s1}}, {0}, s, 1);
    FAIL() << "no error";
  } catch (const cdrheo::Error& e) {
    EXPECT_NE(std::string(e.what()).find("map b"), std::string::npos) << e.what();
  }
}

TEST(Nonaffine, SensitivityAtEachFractionAndOtherNormalisation) {
  const app::Snapshot s0 = packed(6), s1 = waved(s0, 0.05);
  const std::vector<app::NonaffineInterval> iv = {{"a", &s0, &s1}, {"b", &s0, &s1}};
  const app::NonaffineSettings s = settings();
  const auto chosen = app::compare_nonaffine_maps(iv, {0, 1}, s, 1);
  const auto sens = app::nonaffine_sensitivity(iv, {0, 1}, s, {0.1, 0.2, 0.3}, chosen);
  ASSERT_EQ(sens.at_fraction.size(), 3u);
  EXPECT_EQ(sens.at_fraction[0].maps[0].fraction, 0.1);
  EXPECT_EQ(sens.at_fraction[1].maps[0].fraction, 0.2);
  EXPECT_EQ(sens.at_fraction[2].maps[1].fraction, 0.3);
  EXPECT_TRUE(sens.other_normalisation.per_neighbour);
  EXPECT_EQ(sens.other_normalisation.maps[0].fraction, 0.1);
  ASSERT_EQ(sens.common_black.size(), 2u);
  std::size_t both = 0;
  for (std::size_t i = 0; i < kN; ++i) both += sens.other_normalisation.maps[0].black[i] && chosen.maps[0].black[i];
  EXPECT_EQ(sens.common_black[0], both);
  EXPECT_LE(both, 10u);
}

// The ballistic map of velocities v over dt is the map of the displacement
// v dt: the same D^2, the same black set.
TEST(Nonaffine, BallisticMapIsTheMapOfTheVelocityDisplacement) {
  app::Snapshot s0 = packed(8);
  const double dt = 0.1;
  for (std::size_t k = 0; k < kN; ++k) s0.grains.vx[k] = 0.3 * std::sin(s0.grains.y[k]);
  app::Snapshot moved = s0;
  for (std::size_t k = 0; k < kN; ++k) {
    moved.grains.x[k] += s0.grains.vx[k] * dt;
    moved.cell.wrap(moved.grains.x[k], moved.grains.y[k]);
  }
  const app::NonaffineSettings s = settings();
  const auto c = app::compare_nonaffine_maps({{"a", &s0, &moved}}, {0}, s, 1);
  const auto b = app::compare_ballistic(s0, dt, s, c, {0});
  ASSERT_EQ(b.overlap.size(), 1u);
  EXPECT_EQ(b.overlap[0].both, 10u);
  EXPECT_EQ(b.overlap[0].a, 10u);
  EXPECT_DOUBLE_EQ(b.spearman[0], 1.0);
  const auto half = app::compare_ballistic(s0, dt / 2, s, c, {0});  // D^2 / 4: same order, same set
  EXPECT_EQ(half.overlap[0].both, 10u);
}

TEST(Nonaffine, DifferencesAndMarginOfHandMadeMaps) {
  app::NonaffineComparison ref, other;
  ref.maps.resize(1);
  other.maps.resize(1);
  ref.maps[0].black = {1, 0, 1, 0};
  ref.maps[0].d2.d2 = {1.0, 2.0, 4.0, 8.0};
  other.maps[0].black = {1, 1, 0, 0};
  other.maps[0].d2.d2 = {1.0, 2.5, 4.0, 7.0};
  const auto d = app::map_differences(other, ref);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].flips, 2u);
  EXPECT_DOUBLE_EQ(d[0].max_rel_d2, 0.25);  // |2.5 - 2| / 2 beats |7 - 8| / 8
  ref.d2_ref = 3.0;
  EXPECT_DOUBLE_EQ(app::threshold_margin(ref), 1.0 / 3);  // 2 and 4 lie a third from 3
  ref.per_neighbour = true;
  ref.maps[0].d2.d2_per_neighbour = {2.9, 6.0, 0.5, 1.0};
  EXPECT_NEAR(app::threshold_margin(ref), 0.1 / 3, 1e-15);
}

TEST(Nonaffine, MirrorFrameCheckPassesOnAReversedRunAndCatchesAMismatch) {
  const app::Snapshot s0 = packed(9);
  const app::NonaffineSettings s = settings();
  app::ShearContinuation rev = app::continue_shear(s0, cdrheo::ShearParams{}, {0.01}, s.mean_diameter, true);
  const auto c = app::compare_nonaffine_maps({{"d", &rev.start, &rev.at[0]}}, {0}, s, 1);
  EXPECT_NO_THROW(app::check_mirror_frame(rev, c.maps[0], s.cutoff));
  rev.engine_at[0].grains.x[0] += 0.3;  // (grains by id: index = id)
  EXPECT_THROW(app::check_mirror_frame(rev, c.maps[0], s.cutoff), cdrheo::Error);
  const app::ShearContinuation fwd = app::continue_shear(s0, cdrheo::ShearParams{}, {0.01}, s.mean_diameter);
  EXPECT_THROW(app::check_mirror_frame(fwd, c.maps[0], s.cutoff), cdrheo::Error);  // not reversed
}
