// The pressure-controlled sweeps of a study (study/pressure_sweeps.hpp): the
// quick study's points hold the pressure of their I, a step that shrinks
// with I and rows evenly spaced in strain, the prescribed I comes back from
// the target, a bad I is refused, the feedback's constants follow I; and a
// point of several replicas is distrusted when its replicas share a drift of
// nu or a pressure offset.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "base/error.hpp"
#include "store/shear_sweep.hpp"
#include "study/pressure_sweeps.hpp"
#include "study/study.hpp"

using namespace cdrheo;

TEST(PressureSweep, QuickStudyPointsHoldThePressureOfTheirInertialNumber) {
  const app::Study& q = app::load_study(app::studies_dir() + "/quick.toml");
  app::PressureSweepSettings s;
  app::apply_pressure_sweep_preset(q, s, "");
  ASSERT_EQ(s.frictions.size(), 2u);
  const std::vector<app::ShearPoint> pts = app::pressure_sweep(s, 0.4);
  ASSERT_EQ(pts.size(), q.frictions[1].inertial_numbers.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const app::ShearPoint& p = pts[k];
    const double I = q.frictions[1].inertial_numbers[k], D = 2 * q.material.mean_radius;
    EXPECT_NEAR(p.shear.pressure, 4 / std::numbers::pi * std::pow(p.shear.gamma_dot * D / I, 2), 1e-12 * p.shear.pressure);
    EXPECT_NEAR(app::prescribed_inertial_number(p), I, 1e-14);
    EXPECT_EQ(p.nu, q.frictions[1].start_densities[k]);
    EXPECT_EQ(p.shear.mu, 0.4);
    const double h = std::min(q.shear.dstrain, q.pressure.dstrain_per_I * I);
    EXPECT_EQ(p.shear.dstrain, h);
    // A row every sample_every x shear.dstrain of strain at any step (to the nearest step).
    EXPECT_LE(std::abs(p.sample_every * h - q.pressure.sample_every * q.shear.dstrain), 0.5 * h + 1e-15);
    EXPECT_EQ(p.shear.pressure_hold_strain, q.pressure.hold_strain);
    EXPECT_EQ(p.avg_from, q.pressure.avg_from);
  }
  EXPECT_THROW(app::pressure_point(s, 0, 0.0, 0.8), Error);
  EXPECT_THROW(app::pressure_point(s, 0, -0.1, 0.8), Error);
}

// The feedback's constants at I: the strain constant max(tau, c / I), the
// filter strain shrinking like I below filter_below_I and constant without it.
TEST(PressureSweep, FeedbackConstantsFollowTheInertialNumber) {
  const app::Study& q = app::load_study(app::studies_dir() + "/quick.toml");
  app::PressureSweepSettings s;
  app::apply_pressure_sweep_preset(q, s, "");
  ASSERT_EQ(s.filter_below_I, 0.0);
  for (const double I : {0.3, 0.01, 0.001}) {
    const app::ShearPoint p = app::pressure_point(s, 0, I, 0.8);
    EXPECT_EQ(p.shear.pressure_filter_strain, q.pressure.filter_strain);
    EXPECT_EQ(p.shear.pressure_strain, std::max(q.pressure.pressure_strain, q.pressure.pressure_strain_I / I));
  }
  s.filter_below_I = 0.005;
  EXPECT_EQ(app::pressure_point(s, 0, 0.05, 0.8).shear.pressure_filter_strain, q.pressure.filter_strain);
  EXPECT_EQ(app::pressure_point(s, 0, 0.005, 0.8).shear.pressure_filter_strain, q.pressure.filter_strain);
  EXPECT_NEAR(app::pressure_point(s, 0, 0.002, 0.8).shear.pressure_filter_strain, 0.4 * q.pressure.filter_strain, 1e-15);
  EXPECT_NEAR(app::pressure_point(s, 0, 0.001, 0.8).shear.pressure_filter_strain, 0.2 * q.pressure.filter_strain, 1e-15);
}

// A replica point's drift of nu and mean pressure are the combination's, in
// its replica-combined error (measure/replica_mean.hpp): one replica's excursion
// is scatter the point's error carries, a drift or an offset every replica
// shares distrusts it. Steps off the feedback's linear part alone do not.
TEST(PressureSweep, ReplicasShareADriftOrAnOffsetToDistrustThePoint) {
  constexpr double kTarget = 10, kErr = 0.1;  // p / gd^2 target (gd = 1) and each replica's error
  auto run = [](std::uint64_t seed, std::int64_t clamped, double drift_z, double pz) {
    app::ShearPointResult r;
    r.point.seed = seed;
    r.point.shear.pressure = kTarget;
    r.point.shear.gamma_dot = 1;
    r.steady["nu"] = {0.8, 0.001, 100, 4};
    r.steady["p_over_gd2"] = {kTarget + pz * kErr, kErr, 100, 4};
    r.feedback_clamped_steps = clamped;
    r.nu_drift = {drift_z * 0.001, 0.001, 100, 4};
    EXPECT_NEAR(app::nu_drift_z(r), drift_z, 1e-12);
    EXPECT_NEAR(app::pressure_z(r), pz, 1e-12);
    return r;
  };
  std::vector<measure::ReplicaValues> values;
  auto point = [&](std::vector<app::ShearPointResult> runs) { return app::combine_shear_replicas(std::move(runs), values); };
  EXPECT_EQ(app::distrust_reason(point({run(1, 0, 0.5, 1), run(2, 0, -1, -2), run(3, 0, 1, 0)})), "");
  // The offsets' mean, -1/3 of one error, in the combined error max(within, scatter) / sqrt(3).
  const app::ShearPointResult clamped = point({run(1, 0, 0.5, 1), run(2, 12, 0, -2), run(3, 0, 1, 0)});
  EXPECT_EQ(clamped.feedback_clamped_steps, 12);
  EXPECT_NEAR(app::pressure_z(clamped), (-1.0 / 3) / (std::sqrt(7.0 / 3) / std::sqrt(3.0)), 1e-9);
  EXPECT_EQ(app::distrust_reason(clamped), "");
  // One replica's pressure 6 errors off, the others on target: within the scatter.
  EXPECT_EQ(app::distrust_reason(point({run(1, 0, 0, 0), run(2, 0, 0, 0.3), run(3, 0, 0, -6)})), "");
  // Every replica 3 errors low: 3 sqrt(3) = 5.2 combined errors.
  const app::ShearPointResult off = point({run(1, 0, 0.5, -3), run(2, 12, 0, -3), run(3, 0, 1, -3)});
  EXPECT_NEAR(app::pressure_z(off), -3 * std::sqrt(3.0), 1e-9);
  EXPECT_NE(app::distrust_reason(off).find("mean pressure off its target by -5.2 errors"), std::string::npos)
      << app::distrust_reason(off);
  // The quick study's mu = 0, I = 0.3 point: one replica's halves 5.9 errors
  // apart, the others not; the combined drift is -0.8 errors.
  const app::ShearPointResult lone = point({run(1, 0, 0.3, 0), run(2, 0, 0.7, 0), run(3, 0, -5.9, 0)});
  EXPECT_NEAR(app::nu_drift_z(lone), (-4.9 / 3) / (std::sqrt(((0.3 + 1.633) * (0.3 + 1.633) + (0.7 + 1.633) * (0.7 + 1.633) +
                                                        (-5.9 + 1.633) * (-5.9 + 1.633)) / 2) / std::sqrt(3.0)), 1e-3);
  EXPECT_EQ(app::distrust_reason(lone), "");
  // Every replica compressing through its window (the run-layer test's 5.7 errors, three times).
  const app::ShearPointResult drift = point({run(1, 0, 5.7, 0), run(2, 0, 5.2, 0), run(3, 0, 6.1, 0)});
  EXPECT_NEAR(app::nu_drift_z(drift), 5.667 * std::sqrt(3.0), 1e-2);
  EXPECT_NE(app::distrust_reason(drift).find("drifting"), std::string::npos);
}
