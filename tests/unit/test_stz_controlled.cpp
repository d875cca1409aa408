// Figure 17's test of the pressure-controlled points against the fixed-volume
// curve (analysis/stz_controlled.hpp), on the STZ family's edge: residuals,
// the chi2 test and the verdict's conclusion.
#include "analysis/stz_controlled.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "run/shear_point.hpp"
#include "theory/stz.hpp"
#include "theory/stz_linear_limit.hpp"

namespace {

using namespace cdrheo;

constexpr double kA = 1.1, kB = 0.03;  // an edge curve y = a s - b / s, s* = 0.165

// A trusted point with the given steady sigma/p and gd/sqrt(T); under pressure
// control it prescribes I (gamma_dot 1, <D> = 1.4).
app::ShearPointResult point(double s, double s_err, double y, double y_err, double I = 0) {
  app::ShearPointResult r;
  r.point.nu = 0.8;
  if (I > 0) r.point.shear.pressure = app::pressure_at_inertial_number(I, r.point.shear.gamma_dot, r.point.material.mean_diameter());
  r.steady["sigma_over_p"] = {s, s_err, 100, 4};
  r.steady["gd_over_sqrtT"] = {y, y_err, 100, 4};
  r.steady["nu"] = {0.8, 0.001, 100, 4};
  // A controlled run's mean pressure on its target (gamma_dot = 1).
  if (I > 0) r.steady["p_over_gd2"] = {r.point.shear.pressure, 0.01 * r.point.shear.pressure, 100, 4};
  return r;
}

void add(app::SweepOutcome& o, app::ShearPointResult r) {
  o.results.push_back(std::move(r));
  o.failed.emplace_back();
  o.replicas.emplace_back();
}

// Fixed-volume points on the edge curve, nudged by +-0.5 of their error.
app::SweepOutcome fixed_on_edge() {
  app::SweepOutcome o;
  int k = 0;
  for (double s = 0.32; s < 0.62; s += 0.03, ++k)
    add(o, point(s, 0.001, kA * s - kB / s + (k % 2 ? 0.5 : -0.5) * 0.003, 0.003));
  return o;
}

// Controlled points at smaller sigma/p, displaced in gd/sqrt(T) by `shift` errors.
app::SweepOutcome controlled(double shift) {
  app::SweepOutcome o;
  const double I[] = {0.1, 0.05, 0.02, 0.01};
  const double s[] = {0.30, 0.26, 0.22, 0.20};
  for (int k = 0; k < 4; ++k) add(o, point(s[k], 0.002, kA * s[k] - kB / s[k] + shift * 0.004, 0.004, I[k]));
  return o;
}

// The edge's residual is the STZ one in the limit kappa -> 0 at fixed
// A kappa and A / zeta, sign included; its inverse undoes the rate.
TEST(StzEdgeCurve, IsTheLimitOfTheStzResidualAndInverts) {
  theory::StzLinearLimit L;
  L.a = kA, L.b = kB;
  const double kappa = 1e-4;
  const theory::StzParams q{kA / kappa, kappa, kA / kappa / kB};
  for (double s : {0.2, 0.35, 0.6}) {
    const double y = theory::stz_edge_rate(L, s);
    for (double dy : {-0.01, 0.02})
      EXPECT_NEAR(theory::stz_edge_residual(L, s, 0.002, y + dy, 0.004),
                  theory::stz_residual(q, s, 0.002, y + dy, 0.004), 1e-5);
    EXPECT_GT(theory::stz_edge_residual(L, s, 0.002, y + 0.01, 0.004), 0);  // above the curve: positive
    EXPECT_NEAR(theory::stz_edge_stress_ratio(L, y), s, 1e-12);
  }
  EXPECT_NEAR(theory::stz_edge_stress_ratio(L, 0.0), std::sqrt(kB / kA), 1e-15);  // the yield
  EXPECT_THROW(theory::stz_edge_stress_ratio(L, -0.1), Error);
}

TEST(StzControlled, PointsOnTheEdgeCurveFollowIt) {
  const app::StzEdgeAnalysis e = app::analyse_stz_edge(fixed_on_edge(), 0.4, "STZ fit did not converge");
  EXPECT_NEAR(e.fit.a, kA, 0.01);
  EXPECT_NEAR(e.fit.b, kB, 0.002);
  const app::StzControlledPrediction p = app::predict_controlled(e, controlled(0.0));
  ASSERT_EQ(p.I.size(), 4u);
  EXPECT_NEAR(p.I[2], 0.02, 1e-12);
  EXPECT_TRUE(p.on_edge);
  EXPECT_LT(p.rms_residual, 0.5);
  EXPECT_GT(p.p_value, 0.9);
  EXPECT_NEAR(p.lowest_rate_controlled, kA * 0.20 - kB / 0.20, 1e-12);
  EXPECT_NEAR(p.s_on_curve_at_lowest, 0.20, 0.002);
  const std::string v = app::yield_stress_verdict(p);
  EXPECT_NE(v.find("finds no minimum"), std::string::npos) << v;
  EXPECT_NE(v.find("follow the curve below the fixed-volume range"), std::string::npos) << v;
}

// Four points 6 errors of gd/sqrt(T) below the curve (about 4.4 effective
// errors each, with that of sigma/p; chi2 about 78 on 4): the verdict says
// the curve misses them.
TEST(StzControlled, PointsOffTheEdgeCurveAreMissed) {
  const app::StzEdgeAnalysis e = app::analyse_stz_edge(fixed_on_edge(), 0.4, "STZ fit did not converge");
  const app::StzControlledPrediction p = app::predict_controlled(e, controlled(-6.0));
  EXPECT_LT(p.p_value, app::kPredictionMinPValue);
  EXPECT_LT(p.worst_residual, -3.0);
  EXPECT_GT(p.rms_residual, 3.0);
  const std::string v = app::yield_stress_verdict(p);
  EXPECT_NE(v.find("the curve misses them"), std::string::npos) << v;
}

// The paper study's 16 fixed-volume points at mu = 0 (N = 2500, nu 0.60-0.83;
// sigma/p, its error, gd/sqrt(T), its error, from figure 17's table). Their
// STZ fit's 95% interval of 1/zeta reaches 0, but only along the edge
// kappa -> 0, whose yield stays near 0.114: the member with no yield stress,
// 1/zeta = 0 itself, lies hundreds above the chi2 minimum. The verdict is
// judged on s*, so it reads "a yield stress" (it read "no yield stress is
// allowed as well" while it was judged on the 1/zeta interval).
TEST(StzControlled, AYieldStressIsJudgedOnItsOwnIntervalNotOnOneOverZetas) {
  const double rows[][4] = {{0.514128, 0.00103, 0.891412, 0.0108}, {0.504111, 0.00175, 0.885164, 0.0143},
                            {0.491263, 0.001, 0.90172, 0.00338},   {0.476567, 0.00116, 0.860435, 0.00515},
                            {0.459284, 0.000948, 0.824566, 0.00615}, {0.437022, 0.000569, 0.795012, 0.00356},
                            {0.423587, 0.000582, 0.763902, 0.00335}, {0.405355, 0.000689, 0.715637, 0.00352},
                            {0.385225, 0.000955, 0.671489, 0.0025},  {0.359899, 0.00114, 0.623881, 0.00274},
                            {0.332358, 0.000949, 0.555547, 0.00222}, {0.298447, 0.000928, 0.491765, 0.00246},
                            {0.259369, 0.000968, 0.405359, 0.00225}, {0.222045, 0.00109, 0.311779, 0.00195},
                            {0.198522, 0.000928, 0.25677, 0.00167},  {0.176091, 0.000948, 0.199437, 0.00217}};
  app::StzShearAnalysis a;
  theory::StzData d;
  for (const auto& r : rows) {
    d.s.push_back(r[0]), d.s_err.push_back(r[1]), d.y.push_back(r[2]), d.y_err.push_back(r[3]);
  }
  a.s = d.s, a.s_err = d.s_err, a.y = d.y, a.y_err = d.y_err;
  a.fit = theory::fit_stz(d);
  ASSERT_FALSE(a.fit.at_boundary());
  EXPECT_EQ(a.fit.interval95.inv_zeta.lo, 0.0);
  EXPECT_EQ(a.fit.interval95.inv_zeta.lo_end, theory::StzIntervalEnd::open);
  const app::StzControlledPrediction p = app::predict_controlled(a, controlled(0.0));
  std::printf("[measured] 1/zeta %.4g [%.3g, %.3g], s* %.4g [%.4g, %.4g], no-yield member +%.1f in chi2\n", p.inv_zeta,
              p.inv_zeta_lo95, p.inv_zeta_hi95, p.s_star, p.s_star_lo95, p.s_star_hi95, p.delta_chi2_no_yield);
  EXPECT_TRUE(p.inv_zeta_open_at_0);
  EXPECT_GT(p.delta_chi2_no_yield, 100.0);
  EXPECT_FALSE(p.no_yield_allowed95);
  EXPECT_GT(p.s_star_lo95, 0.10);
  EXPECT_LT(p.s_star_lo95, p.s_star);
  EXPECT_GT(p.s_star_hi95, p.s_star);
  const std::string v = app::yield_stress_verdict(p);
  EXPECT_NE(v.find("a yield stress at 95%"), std::string::npos) << v;
  EXPECT_NE(v.find("reaching 0 only along the edge"), std::string::npos) << v;
}

// Points on a curve with no yield stress, y = 2 sinh(1.5 s), nudged by half
// an error: the member with none is within the 95% region.
TEST(StzControlled, NoYieldStressIsAllowedForPointsWithoutOne) {
  app::StzShearAnalysis a;
  theory::StzData d;
  int k = 0;
  for (double s = 0.18; s < 0.52; s += 0.03, ++k) {
    d.s.push_back(s), d.s_err.push_back(0.001);
    d.y.push_back(2 * std::sinh(1.5 * s) + (k % 2 ? 0.5 : -0.5) * 0.003), d.y_err.push_back(0.003);
  }
  a.s = d.s, a.s_err = d.s_err, a.y = d.y, a.y_err = d.y_err;
  a.fit = theory::fit_stz(d);
  const app::StzControlledPrediction p = app::predict_controlled(a, controlled(0.0));
  EXPECT_TRUE(p.no_yield_allowed95) << "no-yield member +" << p.delta_chi2_no_yield;
  EXPECT_LE(p.delta_chi2_no_yield, 3.841);
  EXPECT_NE(app::yield_stress_verdict(p).find("no yield stress"), std::string::npos);
}

}  // namespace
