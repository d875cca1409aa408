// Pressure-controlled simple shear (ShearParams::pressure > 0): the affine
// dilation of the Lees-Edwards cell, hard-disk scale invariance with the
// feedback on, the energy ledger and the stress route with the pressure's
// work, and the fixed-volume state recovered at its own pressure (run layer).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "base/error.hpp"
#include "core/lees_edwards.hpp"
#include "run/shear_point.hpp"
#include "core/material.hpp"
#include "measure/mechanics.hpp"
#include "scene/packing.hpp"
#include "scene/simple_shear.hpp"
#include "shear_test_support.hpp"

namespace {

using cdrheo::LeesEdwardsCell;
using cdrheo::Material;
using cdrheo::Packing;
using cdrheo::ShearParams;
using cdrheo::SimpleShear;
using cdrheo::Tensor2;
using cdrheo::test_probe::StepProbe;

SimpleShear make_sim(std::size_t n, double nu, double mu, double gd, double pressure, std::uint64_t seed = 7,
                     double pressure_strain = ShearParams{}.pressure_strain) {
  ShearParams p;
  p.pressure_strain = pressure_strain;
  p.gamma_dot = gd;
  p.dstrain = 1e-3;
  p.mu = mu;
  p.pressure = pressure;
  p.max_sweeps = 50000;  // converged steps only: an unconverged one may inject energy
  p.pressure_hold_strain = 0;  // these short runs test the dilating dynamics from the first step
  return cdrheo::test_probe::sheared_packing(n, nu, p, seed);
}

}  // namespace

// Scaling the positions and the cell (its offset with it) by s scales every
// minimum-image separation by s, across the sheared boundary too.
TEST(PressureShear, DilationScalesTheCell) {
  LeesEdwardsCell cell(10.0);
  cell.set_offset(3.7);
  const double s = 0.93;
  const double pts[][4] = {{0.5, 4.8, 1.2, -4.9}, {-4.7, 0.1, 4.6, 0.3}, {2.0, -4.95, -3.0, 4.9}, {0, 0, 1, 1}};
  LeesEdwardsCell scaled = cell;
  scaled.dilate_by(s);
  EXPECT_DOUBLE_EQ(scaled.L(), 9.3);
  EXPECT_DOUBLE_EQ(scaled.offset(), 3.7 * s);
  for (const auto& q : pts) {
    const cdrheo::Separation a = cell.separation(q[0], q[1], q[2], q[3]);
    const cdrheo::Separation b = scaled.separation(s * q[0], s * q[1], s * q[2], s * q[3]);
    EXPECT_NEAR(b.dx, s * a.dx, 1e-13);
    EXPECT_NEAR(b.dy, s * a.dy, 1e-13);
    EXPECT_EQ(b.image_y, a.image_y);
  }
}

// gamma_dot = 2^-7 and 2^7, the target pressures in proportion gamma_dot^2:
// the dilation rate is gamma_dot times a pressure ratio, so with the feedback
// on every quantity still scales by an exact power of two at every step.
TEST(PressureShear, PowerOfTwoRatesAreBitIdentical) {
  const double ga = std::ldexp(1.0, -7), gb = std::ldexp(1.0, 7);
  for (const double mu : {0.0, 0.4}) {
    SCOPED_TRACE(testing::Message() << "mu = " << mu);
    SimpleShear a = make_sim(100, 0.8, mu, ga, 64 * ga * ga);
    SimpleShear b = make_sim(100, 0.8, mu, gb, 64 * gb * gb);
    double largest_rate = 0;
    for (int k = 0; k < 500; ++k) {
      a.step();
      b.step();
      ASSERT_EQ(a.step_pressure() / (ga * ga), b.step_pressure() / (gb * gb)) << "step " << k;
      ASSERT_EQ(a.dilation_rate() / ga, b.dilation_rate() / gb) << "step " << k;
      largest_rate = std::max(largest_rate, std::abs(a.dilation_rate() / ga));
    }
    EXPECT_GT(largest_rate, 1e-3);  // the cell did move
    EXPECT_EQ(a.cell().L(), b.cell().L());  // lengths do not scale with gamma_dot
    EXPECT_EQ(a.grains().x, b.grains().x);
  }
}

// The ledger closes step by step with the dilation's work in it, the
// dissipation stays non-negative (it would not if the solver's normal bias
// and the ledger disagreed on the dilation's approach), and the stress route
// closes: int (sigma gamma_dot - 2 p eps_dot) A dt = dissipated + dKE.
// The target is well below the packing's pressure, so the cell expands for
// most of the run and the pressure's work is a large part of the budget (a
// short strain constant: far above the target the error stays at 3).
TEST(PressureShear, EnergyClosesWithThePressureWork) {
  for (const double mu : {0.0, 0.4}) {
    SCOPED_TRACE(testing::Message() << "mu = " << mu);
    SimpleShear s = make_sim(100, 0.8, mu, 1.0, 5.0, 7, 2.0);
    s.enable_energy(true);
    const StepProbe probe(s);
    const bool rot = s.frictional();
    const double ke0 = cdrheo::kinetic_energy(s.grains(), rot);
    double in = 0, diss = 0, shear_in = 0, pressure_in = 0, worst_step = 0, min_diss = 1e300;
    for (int k = 0; k < 2000; ++k) {
      const double ke_before = cdrheo::kinetic_energy(s.grains(), rot);
      s.step();
      const auto& r = s.last();
      ASSERT_TRUE(r.converged) << "step " << k;
      const double ke_after = cdrheo::kinetic_energy(s.grains(), rot);
      const double step_in = r.sllod_work + r.affine_work;
      in += step_in;
      diss += r.dissipated;
      const Tensor2 st = probe.stress();
      shear_in += st.shear_stress() * s.params().dstrain * probe.area();
      pressure_in -= 2 * st.pressure() * probe.eps_dot() * s.dt() * probe.area();
      const double scale = ke_before + std::abs(r.sllod_work) + std::abs(r.affine_work) + std::abs(r.dissipated);
      if (scale > 0) {
        worst_step = std::max(worst_step, std::abs((ke_after - ke_before) - (step_in - r.dissipated)) / scale);
        min_diss = std::min(min_diss, r.dissipated / scale);
      }
    }
    const double dke = cdrheo::kinetic_energy(s.grains(), rot) - ke0;
    const double stress_in = shear_in + pressure_in;
    const double stress_closure = (stress_in - diss - dke) / stress_in;
    std::printf("[measured] mu=%.1f per step %.3g, min diss %.3g, shear work %.6g, pressure work %.6g, "
                "stress route %.3g, nu %.4f\n",
                mu, worst_step, min_diss, shear_in, pressure_in, stress_closure, s.packing_fraction());
    EXPECT_LT(worst_step, 1e-12);
    EXPECT_GT(min_diss, -1e-12);
    EXPECT_LT(pressure_in, -0.05 * shear_in);  // leaving it out would miss the closure by 5%
    EXPECT_LT(std::abs(stress_closure), 2e-3);
  }
}

// A fixed-volume point (N = 400, the quick study's windows: 20 relaxation
// strains of transient, 100 averaged) and a pressure-controlled one at its
// mean pressure, started 0.03 looser from another seed: the controlled
// point settles at the density (within 0.004: one run's pressure error of 5%
// is 0.0016 in nu here) and at sigma/p and T/p within 3 combined errors; the
// ledger closes with the p dA work in it. Measured (default feedback):
//   mu = 0,   nu 0.78: nu +0.0018, z(sigma/p) -2.6, z(T/p) -2.4
//   mu = 0.4, nu 0.75: nu +0.0008, z(sigma/p) -2.1, z(T/p) -0.7
// A filter of 0.01 strain gave z(T/p) = -8 and -11.5 (the feedback's heat
// sink, scene/simple_shear.hpp); a feedback saturating in p, (p - p0)/(p + p0),
// sat 0.009 dense. Replica means: bench/pressure_consistency.cpp.
TEST(PressureShear, PointSettlesAtTheFixedVolumeState) {
  for (const double mu : {0.0, 0.4}) {
    SCOPED_TRACE(testing::Message() << "mu = " << mu);
    cdrheo::app::ShearPoint fixed;
    fixed.nu = mu > 0 ? 0.75 : 0.78;
    fixed.strain = 4;
    fixed.transient_relaxations = 20;
    fixed.window_relaxations = 100;
    fixed.max_strain = 100;
    fixed.shear.mu = mu;
    fixed.shear.tol = 1e-3;
    fixed.seed = 3;
    const auto a = cdrheo::app::run_shear_point(fixed, "fixed", true);
    cdrheo::app::ShearPoint pc = fixed;
    pc.nu = fixed.nu - 0.03;
    pc.seed = 4;
    pc.shear.pressure = a.steady.at("p_over_gd2").mean;
    const auto b = cdrheo::app::run_shear_point(pc, "pressure", true);
    auto z = [&](const char* q, double va, double ea) {
      const auto& m = b.steady.at(q);
      const double zz = (m.mean - va) / std::hypot(m.error, ea);
      std::printf("[measured] mu=%.1f %s: fixed %.5g(%.2g) pressure-controlled %.5g(%.2g) z %+.2f\n", mu, q, va, ea,
                  m.mean, m.error, zz);
      return zz;
    };
    z("nu", fixed.nu, 0.0);
    EXPECT_NEAR(b.steady.at("nu").mean, fixed.nu, 0.004);
    EXPECT_LT(std::abs(z("p_over_gd2", a.steady.at("p_over_gd2").mean, a.steady.at("p_over_gd2").error)), 3.0);
    for (const char* q : {"sigma_over_p", "T_over_p"})
      EXPECT_LT(std::abs(z(q, a.steady.at(q).mean, a.steady.at(q).error)), 3.0);
    std::printf("[measured] mu=%.1f windows [%.3g, %.3g] and [%.3g, %.3g]; closures %.2g, %.2g (stress route)\n", mu,
                a.window_from, a.window_to, b.window_from, b.window_to, b.energy_closure, b.stress_closure);
    EXPECT_EQ(b.feedback_clamped_steps, 0);
    EXPECT_EQ(cdrheo::app::distrust_reason(b), "");
    EXPECT_LT(std::abs(b.energy_closure), 1e-9);
    EXPECT_LT(std::abs(b.stress_closure), 2e-3);
  }
}

// Every step's dilation rate is the documented law of the filtered pressure,
// gamma_dot clamp(e(x) / tau, -b, b) with x = p_f / p0 and e linear on
// [0.1, 4]: the cell compresses below the target and dilates above it, and
// a step off the linear part is flagged.
TEST(PressureShear, DilationRateFollowsTheDocumentedLaw) {
  const double gd = 2.0, p0 = 4 * 64 * gd * gd, tau = ShearParams{}.pressure_strain;
  auto e = [](double x) { return x >= 0.1 ? std::min(x - 1.0, 3.0) : std::log(10 * x) / std::sqrt(10 * x) - 0.9; };
  EXPECT_DOUBLE_EQ(e(0.1), -0.9);  // continuous where the steep branch begins
  SimpleShear s = make_sim(100, 0.8, 0.0, gd, p0);
  int below = 0, above = 0, flagged = 0;
  for (int k = 0; k < 400; ++k) {
    s.step();
    const double x = s.filtered_pressure() / p0;
    const double want = gd * std::clamp(e(x) / tau, -cdrheo::kPressureRateBound, cdrheo::kPressureRateBound);
    ASSERT_NEAR(s.dilation_rate(), want, 1e-12 * gd) << "step " << k << ", x = " << x;
    const bool off = x < 0.1 || x > 4 || std::abs(e(x) / tau) > cdrheo::kPressureRateBound;
    ASSERT_EQ(s.last().feedback_clamped, off) << "step " << k << ", x = " << x;
    (x < 1 ? below : above) += 1;
    flagged += s.last().feedback_clamped;
    if (x < 1) {
      ASSERT_LT(s.dilation_rate(), 0.0);
    } else if (x > 1) {
      ASSERT_GT(s.dilation_rate(), 0.0);
    }
  }
  std::printf("[measured] %d steps below the target, %d above, %d off the linear part\n", below, above, flagged);
  EXPECT_GT(below * above, 0) << "the run should cross its target";
}

// Near jamming dln p / dln nu grows like 1/I, so a point at a small I has a
// long strain constant (0.2 / I in the shipped studies: 200 at I = 0.001).
// A start far below the target pressure still approaches it: below a tenth
// of the target the gain follows the inertial number the filtered pressure
// stands for. Here tau = 1000 at I = 0.02 (a small I's strain constant at an
// I this cell runs quickly): a linear error capped at -1 could compress by
// at most 0.8% in nu in the four strains, to 0.786. Measured: nu 0.8128,
// p_f / p0 0.062, up from 0.01 at 0.5 strain.
TEST(PressureShear, LooseStartReachesASmallInertialNumber) {
  ShearParams p;
  const double I = 0.02, D = Material{}.mean_diameter();
  p.pressure = cdrheo::app::pressure_at_inertial_number(I, p.gamma_dot, D);
  p.pressure_strain = 20 / I;
  p.dstrain = 1e-2 * I;
  p.tol = 1e-3;
  p.pressure_hold_strain = 0;
  SimpleShear s = cdrheo::test_probe::sheared_packing(200, 0.78, p, 5);
  const int steps = static_cast<int>(std::lround(4.0 / p.dstrain));
  for (int k = 0; k < steps; ++k) s.step();
  const double x = s.filtered_pressure() / p.pressure;
  std::printf("[measured] after 4 strains: nu %.4f, p_f / p0 %.3g\n", s.packing_fraction(), x);
  EXPECT_GT(s.packing_fraction(), 0.805);
  EXPECT_GT(x, 0.03);
}

// A window that starts while the cell is still compressing (target near
// nu = 0.82, start at 0.76, window from strain 0.2) is flagged, not averaged:
// at the feedback's bound, or drifting.
TEST(PressureShear, UnsettledWindowIsDistrusted) {
  cdrheo::app::ShearPoint pt;
  pt.nu = 0.76;
  pt.strain = 2;
  pt.avg_from = 0.2;
  pt.shear.tol = 1e-3;
  pt.shear.pressure = 850;
  const auto r = cdrheo::app::run_shear_point(pt, "unsettled", true);
  std::printf("[measured] nu drift over the window: %.3g errors, mean nu %.4f\n", cdrheo::app::nu_drift_z(r), r.steady.at("nu").mean);
  EXPECT_GT(cdrheo::app::nu_drift_z(r), 3.0);
  EXPECT_NE(cdrheo::app::distrust_reason(r).find("had not settled"), std::string::npos)
      << cdrheo::app::distrust_reason(r);
}

// A feedback too slow to reach its target (tau = 1e5 from nu = 0.70, whose
// pressure is far below that of I = 0.05) leaves the window's mean pressure
// off the target, and the point is distrusted for it, whatever the drift.
TEST(PressureShear, MeanPressureOffTheTargetIsDistrusted) {
  cdrheo::app::ShearPoint pt;
  pt.n = 100;
  pt.nu = 0.70;
  pt.strain = 2;
  pt.avg_from = 1;
  pt.shear.tol = 1e-3;
  pt.shear.pressure = cdrheo::app::pressure_at_inertial_number(0.05, pt.shear.gamma_dot, pt.material.mean_diameter());
  pt.shear.pressure_strain = 1e5;
  pt.shear.pressure_hold_strain = 0;
  const auto r = cdrheo::app::run_shear_point(pt, "too slow", true);
  const auto& p = r.steady.at("p_over_gd2");
  std::printf("[measured] mean p / target %.3g, off it by %.3g errors; nu %.4f\n",
              p.mean * pt.shear.gamma_dot * pt.shear.gamma_dot / pt.shear.pressure, cdrheo::app::pressure_z(r), r.steady.at("nu").mean);
  EXPECT_LT(cdrheo::app::pressure_z(r), -4.0);
  EXPECT_NE(cdrheo::app::distrust_reason(r).find("mean pressure off its target"), std::string::npos)
      << cdrheo::app::distrust_reason(r);
}

// I = gd <D> sqrt(rho_s / <p>) with the grains' density 4/pi, from the mean
// p/gd^2 (so independent of gd), its error half the relative error of p.
TEST(PressureShear, InertialNumberFromTheMeanPressure) {
  const double D = 1.4, p = 4 / M_PI * 196.0;  // (D / I)^2 = 196 for I = 0.1
  const cdrheo::measure::MeanError I = cdrheo::app::inertial_number({p, 0.02 * p, 100, 4}, D);
  EXPECT_NEAR(I.mean, 0.1, 1e-15);
  EXPECT_NEAR(I.error, 0.001, 1e-15);
  EXPECT_EQ(I.n, 100u);
  EXPECT_EQ(I.block_size, 4u);
}

TEST(PressureShear, BadFeedbackParametersThrow) {
  ShearParams p;
  p.pressure = -1;
  EXPECT_THROW(cdrheo::check_shear_params(p), cdrheo::Error);
  p.pressure = 1;
  p.pressure_strain = 0;
  EXPECT_THROW(cdrheo::check_shear_params(p), cdrheo::Error);
  p.pressure_strain = 10;
  p.pressure_filter_strain = -1;
  EXPECT_THROW(cdrheo::check_shear_params(p), cdrheo::Error);
  p.pressure_filter_strain = 0.01;
  p.pressure_hold_strain = -0.5;
  EXPECT_THROW(cdrheo::check_shear_params(p), cdrheo::Error);
  p.pressure_hold_strain = 0;
  EXPECT_NO_THROW(cdrheo::check_shear_params(p));
}


