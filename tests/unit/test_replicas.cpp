// Replicas of a state point: the combination of their values and errors
// checked by hand, replica 0 is the point run once (bit for bit), adding
// replicas reuses the cached ones, and an incline point is steady when at
// least half of its replicas are.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "measure/replica_mean.hpp"
#include "store/incline_sweep.hpp"
#include "store/replicas.hpp"
#include "store/shear_sweep.hpp"
#include "test_files.hpp"

using namespace cdrheo;
using measure::MeanError;

namespace {

MeanError me(double mean, double error, std::size_t n = 100, std::size_t block = 4) {
  return {mean, error, n, block};
}

app::ShearPoint tiny_point() {
  app::ShearPoint pt;
  pt.n = 64;
  pt.nu = 0.75;
  pt.strain = 0.2;
  pt.avg_from = 0.05;
  return pt;
}

}  // namespace

TEST(ReplicaMean, OneReplicaIsReturnedUnchanged) {
  const MeanError one = me(0.1 + 0.2, 1.0 / 3.0, 17, 8);
  const measure::ReplicaMean m = measure::combine_replicas(std::vector<MeanError>{one});
  EXPECT_EQ(m.value.mean, one.mean);  // bit for bit, not recomputed
  EXPECT_EQ(m.value.error, one.error);
  EXPECT_EQ(m.value.n, 17u);
  EXPECT_EQ(m.value.block_size, 8u);
  EXPECT_EQ(m.replicas, 1);
  EXPECT_TRUE(std::isnan(m.scatter_error));
}

TEST(ReplicaMean, ScatterLargerThanWithinRunErrorsWins) {
  // Means 1, 3, 2: sample variance ((-1)^2 + 1^2 + 0) / 2 = 1; within-run variance 0.01.
  const auto m = measure::combine_replicas({me(1, 0.1, 10, 2), me(3, 0.1, 20, 8), me(2, 0.1, 30, 4)});
  EXPECT_DOUBLE_EQ(m.value.mean, 2.0);
  EXPECT_DOUBLE_EQ(m.value.error, std::sqrt(1.0 / 3.0));
  EXPECT_DOUBLE_EQ(m.scatter_error, std::sqrt(1.0 / 3.0));
  EXPECT_DOUBLE_EQ(m.within_error, std::sqrt(0.01 / 3.0));
  EXPECT_EQ(m.value.n, 60u);
  EXPECT_EQ(m.value.block_size, 8u);
  EXPECT_EQ(m.replicas, 3);
}

TEST(ReplicaMean, WithinRunErrorsLargerThanScatterWin) {
  // Means 1.0, 1.1: sample variance 0.005; within-run variance (0.25 + 0.49) / 2 = 0.37.
  const auto m = measure::combine_replicas({me(1.0, 0.5), me(1.1, 0.7)});
  EXPECT_DOUBLE_EQ(m.value.mean, 1.05);
  EXPECT_DOUBLE_EQ(m.value.error, std::sqrt(0.37 / 2.0));
  EXPECT_NEAR(m.scatter_error, std::sqrt(0.005 / 2.0), 1e-15);
}

TEST(ReplicaMean, ANaNWithinRunErrorLeavesTheScatter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto m = measure::combine_replicas({me(1.0, nan, 1), me(3.0, 0.1)});
  EXPECT_DOUBLE_EQ(m.value.mean, 2.0);
  EXPECT_DOUBLE_EQ(m.value.error, std::sqrt(2.0 / 2.0));  // variance (1 + 1) / 1, over R = 2
}

TEST(ReplicaMean, EmptyOrMissingQuantityIsAnError) {
  EXPECT_THROW(measure::combine_replicas(std::vector<MeanError>{}), Error);
  std::vector<measure::ReplicaValues> reps(2);
  reps[0].values["p"] = me(1, 0.1);
  reps[1].values["q"] = me(1, 0.1);
  EXPECT_THROW(measure::combine_replicas(reps, "p"), Error);
}

TEST(Replicas, ReplicaZeroIsThePointRunOnceAndAddingReplicasReusesTheCache) {
  const auto dir = test_files::fresh_temp_dir("replicas");
  app::SweepOptions opt;
  opt.cache_dir = dir.string();
  opt.quiet = true;
  opt.threads = 2;
  const app::ShearPoint pt = tiny_point();

  const app::SweepOutcome once = app::run_sweep({pt}, opt);
  EXPECT_TRUE(once.replicas[0].empty());
  EXPECT_EQ(once.computed, 1);

  const app::SweepOutcome two = app::run_sweep({pt}, opt, 2);
  EXPECT_EQ(two.cached, 1);  // replica 0 is the point run once
  EXPECT_EQ(two.computed, 1);
  const app::SweepOutcome three = app::run_sweep({pt}, opt, 3);
  EXPECT_EQ(three.cached, 2);
  EXPECT_EQ(three.computed, 1);

  ASSERT_TRUE(three.failed[0].empty());
  const auto& reps = three.replicas[0];
  ASSERT_EQ(reps.size(), 3u);
  for (int r = 0; r < 3; ++r) EXPECT_EQ(reps[static_cast<std::size_t>(r)].seed, app::replica_seed(pt.seed, r));
  for (const auto& [name, m] : once.results[0].steady) {
    EXPECT_EQ(reps[0].values.at(name).mean, m.mean) << name;
    EXPECT_EQ(reps[0].values.at(name).error, m.error) << name;
    const auto c = measure::combine_replicas(reps, name).value;
    EXPECT_EQ(three.results[0].steady.at(name).mean, c.mean) << name;
    EXPECT_EQ(three.results[0].steady.at(name).error, c.error) << name;
  }
  // Other seeds, other packings: the replicas differ.
  EXPECT_NE(reps[1].values.at("p_over_gd2").mean, reps[0].values.at("p_over_gd2").mean);
  // The series is replica 0's.
  EXPECT_EQ(three.results[0].series.p, once.results[0].series.p);
  std::filesystem::remove_all(dir);
}

namespace {

app::InclineSweepPoint incline_replica(app::FlowStatus status, double nu) {
  app::InclineSweepPoint p;
  p.theta_deg = 20;
  p.status = status;
  p.message = "replica";
  if (status == app::FlowStatus::steady)
    for (const auto& q : app::incline_sweep_quantities()) p.bulk[q] = me(nu, 0.01);
  return p;
}

}  // namespace

TEST(Replicas, InclinePointIsSteadyWhenHalfItsReplicasAre) {
  using app::FlowStatus;
  const auto two_of_three = app::combine_incline_replicas(
      {incline_replica(FlowStatus::drifting, 0), incline_replica(FlowStatus::steady, 0.58),
       incline_replica(FlowStatus::steady, 0.60)},
      {1, 2, 3});
  EXPECT_TRUE(two_of_three.steady());
  EXPECT_DOUBLE_EQ(two_of_three.bulk.at("nu").mean, 0.59);  // the steady replicas only
  EXPECT_NEAR(two_of_three.bulk.at("nu").error, std::sqrt(0.0002 / 2.0), 1e-12);  // scatter 0.0002 > within 1e-4
  EXPECT_NE(two_of_three.message.find("2 of 3 replicas steady"), std::string::npos);
  ASSERT_EQ(two_of_three.replicas.size(), 3u);
  EXPECT_EQ(two_of_three.replicas[0].verdict, "drifting");
  EXPECT_EQ(two_of_three.replicas[2].seed, 3u);

  const auto one_of_three = app::combine_incline_replicas(
      {incline_replica(FlowStatus::steady, 0.6), incline_replica(FlowStatus::stopped, 0),
       incline_replica(FlowStatus::drifting, 0)},
      {1, 2, 3});
  EXPECT_FALSE(one_of_three.steady());
  EXPECT_EQ(one_of_three.status, FlowStatus::stopped);  // the first replica that is not steady
  EXPECT_NE(one_of_three.message.find("1 of 3 replicas steady"), std::string::npos);

  // An untrusted steady replica is not combined.
  auto untrusted = incline_replica(FlowStatus::steady, 0.7);
  untrusted.capped_fraction = 0.5;
  const auto with_untrusted = app::combine_incline_replicas(
      {incline_replica(FlowStatus::steady, 0.6), untrusted}, {1, 2});
  EXPECT_TRUE(with_untrusted.steady());
  EXPECT_DOUBLE_EQ(with_untrusted.bulk.at("nu").mean, 0.6);
}
