#include "analysis/stz_controlled.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "theory/chi2_test.hpp"

namespace cdrheo::app {

namespace {

// The trusted controlled points; the curve's fields are left to the caller.
StzControlledPrediction controlled_points(double mu, const SweepOutcome& controlled) {
  StzControlledPrediction p;
  p.mu = mu;
  for (std::size_t k : trusted_points(controlled)) {
    const ShearPointResult& r = controlled.results[k];
    const auto &s = r.steady.at("sigma_over_p"), &y = r.steady.at("gd_over_sqrtT"), &nu = r.steady.at("nu");
    p.I.push_back(prescribed_inertial_number(r.point));
    p.nu.push_back(nu.mean);
    p.s.push_back(s.mean), p.s_err.push_back(s.error);
    p.y.push_back(y.mean), p.y_err.push_back(y.error);
  }
  return p;
}

// The test statistics of the residuals, and the lowest controlled rate with
// the curve's sigma/p there.
void summarise_residuals(StzControlledPrediction& p) {
  p.chi2 = 0;
  p.worst_residual = 0;
  std::size_t lowest = 0;
  for (std::size_t k = 0; k < p.residual.size(); ++k) {
    p.chi2 += p.residual[k] * p.residual[k];
    if (std::abs(p.residual[k]) > std::abs(p.worst_residual)) p.worst_residual = p.residual[k], p.worst_I = p.I[k];
    if (p.y[k] < p.y[lowest]) lowest = k;
  }
  const int n = static_cast<int>(p.residual.size());
  p.rms_residual = n ? std::sqrt(p.chi2 / n) : std::nan("");
  p.p_value = theory::chi2_p_value(p.chi2, n);
  p.lowest_rate_controlled = n ? p.y[lowest] : std::nan("");
  p.s_at_lowest = n ? p.s[lowest] : std::nan("");
  p.s_at_lowest_err = n ? p.s_err[lowest] : std::nan("");
  p.s_on_curve_at_lowest = n ? p.s_on_curve[lowest] : std::nan("");
}

// Points against the edge curve, as residuals_on_curve does for an STZ fit.
StzCurveResiduals residuals_on_edge(const theory::StzLinearLimit& L, const std::vector<double>& s,
                                    const std::vector<double>& s_err, const std::vector<double>& y,
                                    const std::vector<double>& y_err) {
  StzCurveResiduals r;
  for (std::size_t k = 0; k < s.size(); ++k) {
    r.residual.push_back(theory::stz_edge_residual(L, s[k], s_err[k], y[k], y_err[k]));
    r.s_on_curve.push_back(y[k] >= 0 ? theory::stz_edge_stress_ratio(L, y[k]) : std::nan(""));
  }
  return r;
}

double lowest(const std::vector<double>& v) { return v.empty() ? std::nan("") : *std::min_element(v.begin(), v.end()); }

}  // namespace

StzEdgeAnalysis analyse_stz_edge(const SweepOutcome& fixed, double mu, const std::string& why) {
  StzEdgeAnalysis e;
  e.mu = mu;
  e.why = why;
  for (std::size_t k : trusted_points(fixed)) {
    const ShearPointResult& r = fixed.results[k];
    const auto &s = r.steady.at("sigma_over_p"), &y = r.steady.at("gd_over_sqrtT");
    e.nu.push_back(r.point.nu);
    e.s.push_back(s.mean), e.s_err.push_back(s.error);
    e.y.push_back(y.mean), e.y_err.push_back(y.error);
  }
  e.fit = theory::fit_stz_linear_limit({e.s, e.s_err, e.y, e.y_err});
  StzCurveResiduals r = residuals_on_edge(e.fit, e.s, e.s_err, e.y, e.y_err);
  e.residual = std::move(r.residual);
  e.s_on_curve = std::move(r.s_on_curve);
  return e;
}

StzControlledPrediction predict_controlled(const StzShearAnalysis& shear, const SweepOutcome& controlled) {
  StzControlledPrediction p = controlled_points(shear.mu, controlled);
  StzCurveResiduals r = residuals_on_curve(shear.fit.p, p.s, p.s_err, p.y, p.y_err);
  p.residual = std::move(r.residual);
  p.s_on_curve = std::move(r.s_on_curve);
  summarise_residuals(p);
  p.fixed_points = shear.s.size();
  p.fixed_chi2 = shear.fit.chi2, p.fixed_dof = shear.fit.dof, p.fixed_p_value = shear.fit.p_value;
  p.lowest_rate_fixed = lowest(shear.y);
  p.at_boundary = shear.fit.at_boundary();
  p.s_star = shear.fit.s_star;
  p.s_star_err = shear.fit.s_star_err;
  p.inv_zeta = shear.fit.inv_zeta;
  const theory::StzProfileIntervals& iv = shear.fit.interval95;
  p.inv_zeta_lo95 = p.at_boundary ? 0.0 : iv.inv_zeta.lo;
  p.inv_zeta_hi95 = p.at_boundary ? shear.fit.inv_zeta_upper95 : iv.inv_zeta.hi;
  p.inv_zeta_open_at_0 = !p.at_boundary && iv.inv_zeta.lo_end == theory::StzIntervalEnd::open;
  p.s_star_lo95 = p.at_boundary ? 0.0 : std::tan(iv.theta_star.lo);
  p.s_star_hi95 = p.at_boundary ? shear.fit.s_star_upper95 : std::tan(iv.theta_star.hi);
  p.delta_chi2_no_yield = shear.fit.chi2_no_yield - shear.fit.profile_chi2_min;
  p.no_yield_allowed95 = p.at_boundary || !(p.delta_chi2_no_yield > iv.delta_chi2);
  return p;
}

StzControlledPrediction predict_controlled(const StzEdgeAnalysis& edge, const SweepOutcome& controlled) {
  StzControlledPrediction p = controlled_points(edge.mu, controlled);
  StzCurveResiduals r = residuals_on_edge(edge.fit, p.s, p.s_err, p.y, p.y_err);
  p.residual = std::move(r.residual);
  p.s_on_curve = std::move(r.s_on_curve);
  summarise_residuals(p);
  p.on_edge = true;
  p.edge = edge.fit;
  p.fixed_points = edge.s.size();
  p.fixed_chi2 = edge.fit.chi2, p.fixed_dof = edge.fit.dof, p.fixed_p_value = edge.fit.p_value;
  p.lowest_rate_fixed = lowest(edge.y);
  p.at_boundary = !(edge.fit.b > 0);
  p.no_yield_allowed95 = p.at_boundary;
  p.s_star = edge.fit.s_star;
  p.s_star_err = edge.fit.s_star_err;
  return p;
}

std::string yield_stress_verdict(const StzControlledPrediction& p) {
  char fit[600], reach[600], out[1400];
  if (p.on_edge) {
    char yield[160];
    if (p.at_boundary)
      std::snprintf(yield, sizeof yield, "no yield stress (b = 0)");
    else
      std::snprintf(yield, sizeof yield, "a yield stress s* = sqrt(b / a) = %.3g(%.2g)", p.s_star, p.s_star_err);
    std::snprintf(fit, sizeof fit,
                  "the STZ fit to the %zu fixed-volume points finds no minimum: its iteration walks to the family's "
                  "edge kappa -> 0 (A -> infinity at fixed A kappa and A / zeta), where gd/sqrt(T) = a s - b / s; "
                  "that edge fits them with a = %.4g(%.2g), b = %.3g(%.2g), chi2/dof = %.3g/%d (p = %.2g), and "
                  "gives %s",
                  p.fixed_points, p.edge.a, p.edge.a_err, p.edge.b, p.edge.b_err, p.fixed_chi2, p.fixed_dof,
                  p.fixed_p_value, yield);
  } else if (p.at_boundary) {
    std::snprintf(fit, sizeof fit,
                  "the STZ fit to the %zu fixed-volume points (chi2/dof = %.3g/%d, p = %.2g) has no yield stress "
                  "(1/zeta = 0 is its best value; 1/zeta <= %.3g at 95%%)",
                  p.fixed_points, p.fixed_chi2, p.fixed_dof, p.fixed_p_value, p.inv_zeta_hi95);
  } else {
    // The yield is judged on s*, not on 1/zeta: 1/zeta -> 0 along the edge keeps a finite s* (StzControlledPrediction).
    const char* edge = p.inv_zeta_open_at_0 ? ", reaching 0 only along the edge kappa -> 0, whose yield is finite" : "";
    std::snprintf(fit, sizeof fit,
                  "the STZ fit to the %zu fixed-volume points (chi2/dof = %.3g/%d, p = %.2g) has its best 1/zeta = "
                  "%.3g (95%% interval [%.3g, %.3g]%s) and a yield stress s* = %.3g(%.2g), 95%% interval [%.3g, "
                  "%.3g]; the member with no yield stress (1/zeta = 0) lies %.3g above its chi2 minimum: %s",
                  p.fixed_points, p.fixed_chi2, p.fixed_dof, p.fixed_p_value, p.inv_zeta, p.inv_zeta_lo95,
                  p.inv_zeta_hi95, edge, p.s_star, p.s_star_err, p.s_star_lo95, p.s_star_hi95, p.delta_chi2_no_yield,
                  p.no_yield_allowed95 ? "no yield stress is allowed as well" : "a yield stress at 95%");
  }
  const bool misses = p.p_value < kPredictionMinPValue;
  const bool below = p.lowest_rate_controlled < p.lowest_rate_fixed;
  if (p.s.empty()) {
    std::snprintf(reach, sizeof reach, "no trusted pressure-controlled point tests it");
  } else {
    const char* conclusion = misses  ? "the curve misses them"
                             : below ? "within their errors they follow the curve below the fixed-volume range"
                                     : "they agree with the curve but test the fit, not its limit";
    std::snprintf(reach, sizeof reach,
                  "the %zu pressure-controlled points sit %.2g error bars (RMS) from its curve (chi2 = %.3g on %zu, "
                  "p = %.2g; largest residual %+.3g at I = %g) and reach gd/sqrt(T) = %.3g (the fixed-volume "
                  "points %.3g), with sigma/p = %.4g(%.2g) there against the curve's %.4g: %s",
                  p.s.size(), p.rms_residual, p.chi2, p.s.size(), p.p_value, p.worst_residual, p.worst_I,
                  p.lowest_rate_controlled, p.lowest_rate_fixed, p.s_at_lowest, p.s_at_lowest_err,
                  p.s_on_curve_at_lowest, conclusion);
  }
  std::snprintf(out, sizeof out, "mu = %g: %s; %s.", p.mu, fit, reach);
  return out;
}

}  // namespace cdrheo::app
