#include "app/stz_analysis.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "app/alpha_fit.hpp"
#include "app/sweep_output.hpp"
#include "io/table.hpp"
#include "theory/energy_balance.hpp"

namespace cdrheo::app {

namespace {

constexpr double kDegree = 180.0 / std::numbers::pi;

double sq(double v) { return v * v; }

// Variance of ln alpha_fit(nu) from the covariance of (ln a, b).
double ln_alpha_variance(const theory::ExponentialFit& f, double nu) {
  return sq(f.a_err / f.a) + sq(nu * f.b_err) + 2 * nu * f.cov_ln_a_b;
}

// Correlation of fit parameters i, j of (A, kappa, zeta); NaN where one is
// fixed (zeta on the boundary, error 0).
double correlation(const theory::StzFit& f, int i, int j) {
  return f.err[i] > 0 && f.err[j] > 0 ? f.cov[i][j] / (f.err[i] * f.err[j]) : std::nan("");
}

// ln(pred/meas) / its error over the points where the prediction exists.
StzShearAnalysis::Comparison compare(const std::vector<double>& pred, const std::vector<double>& var_ln_pred,
                                     const std::vector<double>& meas, const std::vector<double>& meas_err) {
  double pull2 = 0, log_ratio = 0;
  int n = 0;
  for (std::size_t k = 0; k < pred.size(); ++k) {
    if (!std::isfinite(pred[k])) continue;
    const double d = std::log(pred[k] / meas[k]);
    pull2 += d * d / (var_ln_pred[k] + sq(meas_err[k] / meas[k]));
    log_ratio += d;
    ++n;
  }
  if (n == 0) return {std::nan(""), std::nan("")};
  return {std::exp(log_ratio / n), std::sqrt(pull2 / n)};
}

}  // namespace

StzShearAnalysis analyse_stz_sweep(const SweepOutcome& sweep, double mu, double alpha_max_nu) {
  StzShearAnalysis a;
  a.mu = mu;
  double mean_radius = 0;
  std::vector<double> s_means_err, y_means_err;
  for (std::size_t k : trusted_points(sweep)) {
    const ShearPointResult& r = sweep.results[k];
    const auto& st = r.steady;
    a.nu.push_back(r.point.nu);
    a.s.push_back(st.at("sigma_over_p").mean);
    a.s_err.push_back(st.at("sigma_over_p").error);
    a.y.push_back(st.at("gd_over_sqrtT").mean);
    a.y_err.push_back(st.at("gd_over_sqrtT").error);
    a.Tp.push_back(st.at("T_over_p").mean);
    a.Tp_err.push_back(st.at("T_over_p").error);
    a.alpha.push_back(st.at("alpha").mean);
    a.alpha_err.push_back(st.at("alpha").error);
    // Ratios of the steady means; errors in quadrature (correlations ignored).
    const auto& P = st.at("p_over_gd2");
    const auto& S = st.at("sigma_over_gd2");
    const auto& T = st.at("T_over_gd2");
    const double rel_p = P.error / P.mean, rel_s = S.error / S.mean, rel_T = T.error / T.mean;
    a.s_means.push_back(S.mean / P.mean);
    s_means_err.push_back(a.s_means.back() * std::hypot(rel_s, rel_p));
    a.y_means.push_back(1.0 / std::sqrt(T.mean));
    y_means_err.push_back(a.y_means.back() * rel_T / 2);
    a.Tp_means.push_back(T.mean / P.mean);
    a.Tp_means_err.push_back(a.Tp_means.back() * std::hypot(rel_T, rel_p));
    mean_radius = r.point.material.mean_radius;
  }
  a.alpha_max_nu = alpha_max_nu;
  a.alpha_fit = fit_alpha_vs_nu(sweep, alpha_max_nu);
  a.fit = theory::fit_stz({a.s, a.s_err, a.y, a.y_err});

  const theory::StzParams& p = a.fit.p;
  // f(s(y), params) = y: ds = -(grad_params f . dparams) / f'(s).
  a.s_at_reference = theory::stz_stress_ratio(p, kReferenceRate);
  a.s_at_reference_err = std::sqrt(theory::propagate(a.fit.cov, theory::stz_rate_grad(p, a.s_at_reference))) /
                         theory::stz_rate_ds(p, a.s_at_reference);
  std::vector<double> var_balance, var_theory;
  for (std::size_t k = 0; k < a.s.size(); ++k) {
    const double s = a.s[k], y = a.y[k];
    a.residual.push_back(theory::stz_residual(p, s, a.s_err[k], y, a.y_err[k]));
    a.s_on_curve.push_back(theory::stz_stress_ratio(p, y));
    const double alpha_nu = a.alpha_fit.a * std::exp(a.alpha_fit.b * a.nu[k]);
    const double var_alpha = ln_alpha_variance(a.alpha_fit, a.nu[k]);
    a.Tp_alpha_measured.push_back(theory::steady_T_over_p(mean_radius, s, y, a.alpha[k]));
    a.Tp_balance.push_back(theory::steady_T_over_p(mean_radius, a.s_means[k], a.y_means[k], alpha_nu));
    var_balance.push_back(sq(s_means_err[k] / a.s_means[k]) + sq(y_means_err[k] / a.y_means[k]) + var_alpha);
    a.Tp_balance_err.push_back(a.Tp_balance.back() * std::sqrt(var_balance.back()));
    // The full theory needs f(s) > 0: a point at or below the fitted yield has no prediction.
    const double f = s > 0 ? theory::stz_rate(p, s) : 0.0;
    if (f > 0) {
      const theory::Vec3 g = theory::stz_rate_grad(p, s);
      const double dlnf_ds = 1.0 / s + theory::stz_rate_ds(p, s) / f;
      var_theory.push_back(sq(a.s_err[k] * dlnf_ds) + theory::propagate(a.fit.cov, g) / (f * f) + var_alpha);
      a.Tp_theory.push_back(theory::steady_T_over_p(mean_radius, s, f, alpha_nu));
      a.Tp_theory_err.push_back(a.Tp_theory.back() * std::sqrt(var_theory.back()));
    } else {
      var_theory.push_back(std::nan(""));
      a.Tp_theory.push_back(std::nan(""));
      a.Tp_theory_err.push_back(std::nan(""));
    }
  }
  a.balance_vs_means = compare(a.Tp_balance, var_balance, a.Tp_means, a.Tp_means_err);
  a.theory_vs_means = compare(a.Tp_theory, var_theory, a.Tp_means, a.Tp_means_err);
  a.theory_vs_rows = compare(a.Tp_theory, var_theory, a.Tp, a.Tp_err);
  return a;
}

void write_stz_h5(io::H5Writer& h5, const std::string& group, const StzShearAnalysis& a) {
  const std::string g = group + "/fit";
  const theory::StzFit& f = a.fit;
  h5.attr(g, "model", "gd/sqrt(T) = A [sinh(kappa s) - cosh(kappa s)/(zeta s)], s = sigma/p; simple-shear points only");
  h5.attr(g, "method",
          "GSL multifit_nlinear (LM trust region) in (A, kappa, 1/zeta), weights 1/(y_err^2 + (f'(s) s_err)^2) iterated "
          "to convergence; if the best 1/zeta <= 0, the fit constrained to 1/zeta >= 0 is the 2-parameter one at "
          "1/zeta = 0 (A sinh(kappa s)); 95% upper limit on 1/zeta where the profile chi2 rises by 2.71");
  h5.attr(g, "mu", a.mu);
  h5.attr(g, "at_boundary", f.at_boundary() ? 1 : 0);
  const char* names[3] = {"A", "kappa", "zeta"};
  const double values[3] = {f.p.A, f.p.kappa, f.p.zeta};
  for (int i = 0; i < 3; ++i) {
    h5.attr(g, names[i], values[i]);
    h5.attr(g, std::string(names[i]) + "_err", f.err[i]);
    for (int j = i + 1; j < 3; ++j)
      h5.attr(g, std::string("corr_") + names[i] + "_" + names[j], correlation(f, i, j));
  }
  std::vector<double> cov;
  for (const auto& row : f.cov) cov.insert(cov.end(), row.begin(), row.end());
  h5.dataset2d(g + "/covariance", cov, 3, 3);
  h5.attr(g, "chi2", f.chi2);
  h5.attr(g, "dof", f.dof);
  h5.attr(g, "points", static_cast<int>(a.s.size()));
  h5.attr(g, "outer_iterations", f.outer_iterations);
  h5.attr(g, "s_star", f.s_star);
  h5.attr(g, "s_star_err", f.s_star_err);
  h5.attr(g, "repose_angle_deg", f.theta_star * kDegree);
  h5.attr(g, "repose_angle_deg_err", f.theta_star_err * kDegree);
  h5.attr(g, "inv_zeta", f.inv_zeta);
  h5.attr(g, "inv_zeta_err", f.inv_zeta_err);
  h5.attr(g, "inv_zeta_free", f.inv_zeta_free);
  h5.attr(g, "inv_zeta_free_err", f.inv_zeta_free_err);
  h5.attr(g, "inv_zeta_upper95", f.inv_zeta_upper95);
  h5.attr(g, "zeta_lower95", f.zeta_lower95);
  h5.attr(g, "s_star_upper95", f.s_star_upper95);
  h5.attr(g, "repose_angle_deg_upper95", f.theta_star_upper95 * kDegree);
  h5.attr(g, "reference_rate", kReferenceRate);
  h5.attr(g, "sigma_over_p_at_reference_rate", a.s_at_reference);
  h5.attr(g, "sigma_over_p_at_reference_rate_err", a.s_at_reference_err);

  const std::string ga = group + "/alpha_fit";
  write_alpha_fit(h5, ga, a.alpha_fit, a.alpha_max_nu);

  const std::string gc = group + "/closure";
  h5.attr(gc, "relation", "T/p = <R> (sigma/p) (gd/sqrt T) / alpha (steady energy balance)");
  const std::pair<const char*, const StzShearAnalysis::Comparison*> comps[] = {
      {"balance_vs_means", &a.balance_vs_means}, {"theory_vs_means", &a.theory_vs_means},
      {"theory_vs_rows", &a.theory_vs_rows}};
  for (const auto& [name, c] : comps) {
    h5.attr(gc, std::string(name) + "_mean_ratio", c->mean_ratio);
    h5.attr(gc, std::string(name) + "_rms_pull", c->rms_pull);
  }

  const std::string gp = group + "/points";
  const std::pair<const char*, const std::vector<double>*> cols[] = {
      {"nu", &a.nu},
      {"sigma_over_p", &a.s},
      {"sigma_over_p_err", &a.s_err},
      {"gd_over_sqrtT", &a.y},
      {"gd_over_sqrtT_err", &a.y_err},
      {"sigma_eff", &a.fit.sigma_eff},
      {"residual", &a.residual},
      {"sigma_over_p_on_curve", &a.s_on_curve},
      {"T_over_p", &a.Tp},
      {"T_over_p_err", &a.Tp_err},
      {"sigma_over_p_means", &a.s_means},
      {"gd_over_sqrtT_means", &a.y_means},
      {"T_over_p_means", &a.Tp_means},
      {"T_over_p_means_err", &a.Tp_means_err},
      {"T_over_p_balance", &a.Tp_balance},
      {"T_over_p_balance_err", &a.Tp_balance_err},
      {"T_over_p_theory", &a.Tp_theory},
      {"T_over_p_theory_err", &a.Tp_theory_err},
      {"T_over_p_alpha_measured", &a.Tp_alpha_measured}};
  for (const auto& [name, v] : cols) h5.dataset(gp + "/" + name, *v);
}

void write_stz_tables(const FigureOutput& out, const std::string& tag, const StzShearAnalysis& a) {
  const theory::StzFit& f = a.fit;
  const auto corr = [&f](int i, int j) { return correlation(f, i, j); };
  io::write_table(out.file("fit_" + tag + ".dat"),
                  {"mu", "A", "A_err", "kappa", "kappa_err", "zeta", "zeta_err", "chi2", "dof", "s_star", "s_star_err",
                   "theta_deg", "theta_deg_err", "corr_A_kappa", "corr_A_zeta", "corr_kappa_zeta", "balance_means_ratio",
                   "balance_means_rms_pull", "theory_means_ratio", "theory_means_rms_pull", "inv_zeta", "inv_zeta_err", "reference_rate",
                   "s_at_reference", "s_at_reference_err", "theory_rows_ratio", "theory_rows_rms_pull", "at_boundary",
                   "inv_zeta_free", "inv_zeta_free_err", "inv_zeta_upper95", "zeta_lower95", "s_star_upper95",
                   "theta_deg_upper95"},
                  {{a.mu},
                   {f.p.A},
                   {f.err[0]},
                   {f.p.kappa},
                   {f.err[1]},
                   {f.p.zeta},
                   {f.err[2]},
                   {f.chi2},
                   {static_cast<double>(f.dof)},
                   {f.s_star},
                   {f.s_star_err},
                   {f.theta_star * kDegree},
                   {f.theta_star_err * kDegree},
                   {corr(0, 1)},
                   {corr(0, 2)},
                   {corr(1, 2)},
                   {a.balance_vs_means.mean_ratio},
                   {a.balance_vs_means.rms_pull},
                   {a.theory_vs_means.mean_ratio},
                   {a.theory_vs_means.rms_pull},
                   {f.inv_zeta},
                   {f.inv_zeta_err},
                   {kReferenceRate},
                   {a.s_at_reference},
                   {a.s_at_reference_err},
                   {a.theory_vs_rows.mean_ratio},
                   {a.theory_vs_rows.rms_pull},
                   {f.at_boundary() ? 1.0 : 0.0},
                   {f.inv_zeta_free},
                   {f.inv_zeta_free_err},
                   {f.inv_zeta_upper95},
                   {f.zeta_lower95},
                   {f.s_star_upper95},
                   {f.theta_star_upper95 * kDegree}},
                  out.header_lines());
  io::write_table(out.file("stz_shear_" + tag + ".dat"),
                  {"nu", "sigma_over_p", "sigma_over_p_err", "gd_over_sqrtT", "gd_over_sqrtT_err", "sigma_eff",
                   "residual", "sigma_over_p_on_curve", "T_over_p", "T_over_p_err", "T_over_p_balance",
                   "T_over_p_balance_err", "T_over_p_theory", "T_over_p_theory_err", "T_over_p_alpha_measured",
                   "T_over_p_means", "T_over_p_means_err", "sigma_over_p_means", "gd_over_sqrtT_means"},
                  {a.nu, a.s, a.s_err, a.y, a.y_err, f.sigma_eff, a.residual, a.s_on_curve, a.Tp, a.Tp_err,
                   a.Tp_balance, a.Tp_balance_err, a.Tp_theory, a.Tp_theory_err, a.Tp_alpha_measured, a.Tp_means,
                   a.Tp_means_err, a.s_means, a.y_means},
                  out.header_lines());
  double s_max = f.s_star;
  for (double s : a.s) s_max = std::max(s_max, s);
  std::vector<double> cs, cy;
  const int n = 200;
  for (int k = 0; k <= n; ++k) {
    const double s = f.s_star + (1.1 * s_max - f.s_star) * k / n;
    cs.push_back(s);
    cy.push_back(k == 0 ? 0.0 : theory::stz_rate(f.p, s));
  }
  io::write_table(out.file("curve_" + tag + ".dat"), {"sigma_over_p", "gd_over_sqrtT"}, {cs, cy}, out.header_lines());
}

// The parameters are, to first order, linear in the steady means they are
// fitted to. The golden steady means carry 4 x (3 x block SE) (replicas
// scatter 3x the block SE, measured): the same inflation applied to the
// parameter errors gives 12 x their standard errors. Keys only for what the
// fit has: zeta and theta* inside the region; on the boundary (zeta = inf,
// theta* = 0 exactly) the upper limit on 1/zeta instead. Its scale is the
// error of 1/zeta the chi2 rise implies near the limit, (limit - 0) / 1.645:
// the free fit's local 1/zeta error is no guide there (measured at mu = 0.4,
// quick: 0.13 against a limit of 0.042, the chi2 surface is far from
// quadratic). The region itself is an exact key.
void golden_stz(FigureOutput& out, const std::string& tag, const StzShearAnalysis& a) {
  const theory::StzFit& f = a.fit;
  out.golden("stz_at_boundary_" + tag, f.at_boundary() ? 1.0 : 0.0, 0.0, 0.0,
             "1 if the best 1/zeta <= 0 put the fit on the boundary 1/zeta = 0 (no yield stress); exact");
  const char* why = "fitted STZ parameter; tol = 4 x (3 x its standard error), as for the steady means it is fitted to";
  out.golden("stz_A_" + tag, f.p.A, 0.0, 12 * f.err[0], why);
  out.golden("stz_kappa_" + tag, f.p.kappa, 0.0, 12 * f.err[1], why);
  if (!f.at_boundary()) out.golden("stz_zeta_" + tag, f.p.zeta, 0.0, 12 * f.err[2], why);
  char key[64];
  std::snprintf(key, sizeof key, "stz_sigma_over_p_at_rate%.2g_%s", kReferenceRate, tag.c_str());
  out.golden(key, a.s_at_reference, 0.0, 12 * a.s_at_reference_err,
             "fitted sigma/p at a fixed gd/sqrt(T); tol = 4 x (3 x its propagated standard error)");
  if (f.at_boundary())
    out.golden("stz_inv_zeta_upper95_" + tag, f.inv_zeta_upper95, 0.0, 12 * f.inv_zeta_upper95 / 1.645,
               "95% upper limit on 1/zeta (fit at 1/zeta = 0); tol = 4 x (3 x the 1/zeta error limit/1.645 it implies)");
  else
    out.golden("stz_repose_deg_" + tag, f.theta_star * kDegree, 0.0, 12 * f.theta_star_err * kDegree,
               "predicted repose angle; tol = 4 x (3 x its propagated standard error)");
}

std::string summarize_stz(const StzShearAnalysis& a) {
  const theory::StzFit& f = a.fit;
  char zeta[200], limit[160], closure[300], buf[900];
  if (f.at_boundary())
    std::snprintf(zeta, sizeof zeta,
                  "zeta=inf (1/zeta <= %.3g at 95%%; free fit 1/zeta=%.3g(%.2g) <= 0: no yield stress, fit at 1/zeta=0)",
                  f.inv_zeta_upper95, f.inv_zeta_free, f.inv_zeta_free_err);
  else
    std::snprintf(zeta, sizeof zeta, "zeta=%.4g(%.2g) [1/zeta=%.3g(%.2g), <= %.3g at 95%%]", f.p.zeta, f.err[2],
                  f.inv_zeta, f.inv_zeta_err, f.inv_zeta_upper95);
  if (f.at_boundary())
    std::snprintf(limit, sizeof limit, "s*=0 (<= %.3g at 95%%) theta*=0 (<= %.3g deg at 95%%)", f.s_star_upper95,
                  f.theta_star_upper95 * kDegree);
  else
    std::snprintf(limit, sizeof limit, "s*=%.4g(%.2g) theta*=%.3g(%.2g) deg", f.s_star, f.s_star_err,
                  f.theta_star * kDegree, f.theta_star_err * kDegree);
  std::snprintf(closure, sizeof closure,
                "T/p closure (pred/meas, rms pull): balance vs <T>/<p> %.3g (%.2g), theory vs <T>/<p> %.3g (%.2g), "
                "theory vs row-by-row T/p %.3g (%.2g)",
                a.balance_vs_means.mean_ratio, a.balance_vs_means.rms_pull, a.theory_vs_means.mean_ratio,
                a.theory_vs_means.rms_pull, a.theory_vs_rows.mean_ratio, a.theory_vs_rows.rms_pull);
  std::snprintf(buf, sizeof buf, "mu=%g: A=%.4g(%.2g) kappa=%.4g(%.2g) %s chi2/dof=%.3g/%d %s; %s", a.mu, f.p.A,
                f.err[0], f.p.kappa, f.err[1], zeta, f.chi2, f.dof, limit, closure);
  return buf;
}

StzInclinePrediction predict_incline(const StzShearAnalysis& shear, const InclineSweepOutcome& incline) {
  StzInclinePrediction p;
  p.mu = shear.mu;
  const theory::StzParams& q = shear.fit.p;
  double sum2 = 0;
  for (std::size_t k : incline.steady_points()) {
    const InclineSweepPoint& pt = incline.points[k];
    const auto& s = pt.bulk.at("sigma_over_p");
    const auto& y = pt.bulk.at("gd_over_sqrtT");
    const auto& nu = pt.bulk.at("nu");
    p.theta_deg.push_back(pt.theta_deg);
    p.nu.push_back(nu.mean), p.nu_err.push_back(nu.error);
    p.s.push_back(s.mean), p.s_err.push_back(s.error);
    p.y.push_back(y.mean), p.y_err.push_back(y.error);
    p.residual.push_back(theory::stz_residual(q, s.mean, s.error, y.mean, y.error));
    p.s_on_curve.push_back(y.mean >= 0 ? theory::stz_stress_ratio(q, y.mean) : std::nan(""));
    sum2 += p.residual.back() * p.residual.back();
  }
  p.rms_residual = p.residual.empty() ? std::nan("") : std::sqrt(sum2 / static_cast<double>(p.residual.size()));
  p.lowest_steady_deg = incline.lowest_steady_deg();
  p.highest_stopped_below_deg = std::nan("");
  for (const auto& pt : incline.points)
    if (pt.failed.empty() && pt.status == FlowStatus::stopped && pt.theta_deg < p.lowest_steady_deg &&
        !(pt.theta_deg <= p.highest_stopped_below_deg))
      p.highest_stopped_below_deg = pt.theta_deg;
  // On the boundary (no yield stress) theta* = 0 with error 0; the upper limit says how far it may go.
  p.fit_at_boundary = shear.fit.at_boundary();
  p.predicted_repose_deg = shear.fit.theta_star * kDegree;
  p.predicted_repose_err_deg = shear.fit.theta_star_err * kDegree;
  p.predicted_repose_upper95_deg = shear.fit.theta_star_upper95 * kDegree;
  return p;
}

void write_incline_prediction(const FigureOutput& out, io::H5Writer& h5, const std::string& group,
                              const std::string& tag, const StzInclinePrediction& p) {
  h5.attr(group, "what", "incline bulk points as predictions of the shear STZ fit (not fitted)");
  h5.attr(group, "rms_residual", p.rms_residual);
  h5.attr(group, "steady_points", static_cast<int>(p.theta_deg.size()));
  h5.attr(group, "lowest_steady_deg", p.lowest_steady_deg);
  h5.attr(group, "highest_stopped_below_deg", p.highest_stopped_below_deg);
  h5.attr(group, "predicted_repose_deg", p.predicted_repose_deg);
  h5.attr(group, "predicted_repose_deg_err", p.predicted_repose_err_deg);
  h5.attr(group, "predicted_repose_deg_upper95", p.predicted_repose_upper95_deg);
  h5.attr(group, "fit_at_boundary", p.fit_at_boundary ? 1 : 0);
  const std::vector<std::string> names = {"theta_deg", "nu", "nu_err", "sigma_over_p", "sigma_over_p_err",
                                          "gd_over_sqrtT", "gd_over_sqrtT_err", "residual", "sigma_over_p_on_curve"};
  const std::vector<std::vector<double>> cols = {p.theta_deg, p.nu, p.nu_err, p.s, p.s_err,
                                                 p.y, p.y_err, p.residual, p.s_on_curve};
  for (std::size_t k = 0; k < names.size(); ++k) h5.dataset(group + "/" + names[k], cols[k]);
  io::write_table(out.file("stz_incline_" + tag + ".dat"), names, cols, out.header_lines());
  io::write_table(out.file("incline_summary_" + tag + ".dat"),
                  {"mu", "steady_points", "rms_residual", "lowest_steady_deg", "highest_stopped_below_deg",
                   "predicted_repose_deg", "predicted_repose_deg_err", "predicted_repose_deg_upper95", "fit_at_boundary"},
                  {{p.mu},
                   {static_cast<double>(p.theta_deg.size())},
                   {p.rms_residual},
                   {p.lowest_steady_deg},
                   {p.highest_stopped_below_deg},
                   {p.predicted_repose_deg},
                   {p.predicted_repose_err_deg},
                   {p.predicted_repose_upper95_deg},
                   {p.fit_at_boundary ? 1.0 : 0.0}},
                  out.header_lines());
}

std::string summarize_incline_prediction(const StzInclinePrediction& p) {
  char repose[160], buf[500];
  if (p.fit_at_boundary)
    std::snprintf(repose, sizeof repose, "predicted 0 (no yield stress in the shear fit; <= %.3g deg at 95%%)",
                  p.predicted_repose_upper95_deg);
  else
    std::snprintf(repose, sizeof repose, "predicted %.3g(%.2g) deg", p.predicted_repose_deg, p.predicted_repose_err_deg);
  std::snprintf(buf, sizeof buf,
                "mu=%g incline: %zu steady points, RMS residual from the shear fit %.3g error bars; repose angle %s, "
                "measured: stopped at %.3g deg, lowest steady %.3g deg",
                p.mu, p.theta_deg.size(), p.rms_residual, repose, p.highest_stopped_below_deg, p.lowest_steady_deg);
  return buf;
}

}  // namespace cdrheo::app
