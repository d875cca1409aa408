// The pressure-controlled sweeps of a study (study/pressure_sweeps.hpp): the
// quick study's points hold the pressure of their I, a step that shrinks
// with I and rows evenly spaced in strain, the prescribed I comes back from
// the target, a bad I is refused; and a point of several replicas is
// distrusted when any replica's feedback was clamped or its nu drifted.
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

// A replica point takes its worst replica's diagnostics. Steps off the
// feedback's linear part alone do not distrust it; a mean pressure off its
// target or a drifting packing fraction in any replica does.
TEST(PressureSweep, AnyReplicasPressureOffTargetOrDriftDistrustsThePoint) {
  auto run = [](std::uint64_t seed, std::int64_t clamped, double drift, double pz) {
    app::ShearPointResult r;
    r.point.seed = seed;
    r.point.shear.pressure = 10;
    r.steady["nu"] = {0.8, 0.001, 100, 4};
    r.feedback_clamped_steps = clamped;
    r.nu_drift_z = drift;
    r.pressure_z = pz;
    return r;
  };
  std::vector<measure::ReplicaValues> values;
  auto point = [&](std::vector<app::ShearPointResult> runs) { return app::combine_shear_replicas(std::move(runs), values); };
  EXPECT_EQ(app::distrust_reason(point({run(1, 0, 0.5, 1), run(2, 0, -1, -2), run(3, 0, 1, 0)})), "");
  const app::ShearPointResult clamped = point({run(1, 0, 0.5, 1), run(2, 12, 0, -3.5), run(3, 0, 1, 0)});
  EXPECT_EQ(clamped.feedback_clamped_steps, 12);
  EXPECT_EQ(clamped.pressure_z, -3.5);
  EXPECT_EQ(app::distrust_reason(clamped), "");
  const app::ShearPointResult off = point({run(1, 0, 0.5, 1), run(2, 12, 0, -4.5), run(3, 0, 1, 0)});
  EXPECT_NE(app::distrust_reason(off).find("mean pressure off its target by -4.5 errors"), std::string::npos)
      << app::distrust_reason(off);
  const app::ShearPointResult drift = point({run(1, 0, 0.5, 0), run(2, 0, 1, 0), run(3, 0, -6, 0)});
  EXPECT_EQ(drift.nu_drift_z, -6);
  EXPECT_NE(app::distrust_reason(drift).find("drifting"), std::string::npos);
}
