#include "figkit/stz_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "io/table.hpp"

namespace cdrheo::app {

namespace {

// fit_<tag>.dat's one row, as (column, value). Columns are appended, never
// reordered: figures/14_money/plot.gp reads them by number.
std::vector<std::pair<std::string, double>> fit_row(const StzShearAnalysis& a) {
  const theory::StzFit& f = a.fit;
  const auto corr = [&f](int i, int j) { return parameter_correlation(f, i, j); };
  std::vector<std::pair<std::string, double>> row = {
      {"mu", a.mu}, {"A", f.p.A}, {"A_err", f.err[0]}, {"kappa", f.p.kappa}, {"kappa_err", f.err[1]},
      {"zeta", f.p.zeta}, {"zeta_err", f.err[2]}, {"chi2", f.chi2}, {"dof", static_cast<double>(f.dof)},
      {"s_star", f.s_star}, {"s_star_err", f.s_star_err}, {"theta_deg", f.theta_star * kDegree},
      {"theta_deg_err", f.theta_star_err * kDegree}, {"corr_A_kappa", corr(0, 1)}, {"corr_A_zeta", corr(0, 2)},
      {"corr_kappa_zeta", corr(1, 2)}, {"balance_means_ratio", a.balance_vs_means.mean_ratio},
      {"balance_means_rms_pull", a.balance_vs_means.rms_pull}, {"theory_means_ratio", a.theory_vs_means.mean_ratio},
      {"theory_means_rms_pull", a.theory_vs_means.rms_pull}, {"inv_zeta", f.inv_zeta}, {"inv_zeta_err", f.inv_zeta_err},
      {"reference_rate", kReferenceRate}, {"s_at_reference", a.s_at_reference},
      {"s_at_reference_err", a.s_at_reference_err}, {"theory_rows_ratio", a.theory_vs_rows.mean_ratio},
      {"theory_rows_rms_pull", a.theory_vs_rows.rms_pull}, {"at_boundary", f.at_boundary() ? 1.0 : 0.0},
      {"inv_zeta_free", f.inv_zeta_free}, {"inv_zeta_free_err", f.inv_zeta_free_err},
      {"inv_zeta_upper95", f.inv_zeta_upper95}, {"zeta_lower95", f.zeta_lower95}, {"s_star_upper95", f.s_star_upper95},
      {"theta_deg_upper95", f.theta_star_upper95 * kDegree}, {"p_value", f.p_value},
      {"pivot_s1", f.pivots.s1}, {"pivot_s2", f.pivots.s2}, {"u1", f.pivot_params[0]}, {"u1_err", f.pivot_err[0]},
      {"u2", f.pivot_params[1]}, {"u2_err", f.pivot_err[1]}, {"corr_u1_u2", f.pivot_corr[0][1]},
      {"corr_u1_kappa", f.pivot_corr[0][2]}, {"corr_u2_kappa", f.pivot_corr[1][2]}};
  // Profile intervals (the end kinds are in the HDF5 file: a 0 or inf end is the boundary or open).
  for (const auto& [level, iv] : {std::pair{"68", &f.interval68}, std::pair{"95", &f.interval95}})
    for (const StzNamedInterval& n : named_intervals(*iv)) {
      const std::string name = n.name == "repose_angle_deg" ? "theta_deg" : n.name;
      row.emplace_back(name + "_lo" + level, n.interval.lo);
      row.emplace_back(name + "_hi" + level, n.interval.hi);
    }
  return row;
}

// curve_<tag>.dat: a fitted branch sampled from its yield s* (rate 0) to
// 1.1 x the largest sigma/p of the points.
template <class Rate>
void write_curve(const FigureOutput& out, const std::string& tag, double s_star, const std::vector<double>& s,
                 Rate rate) {
  double s_max = s_star;
  for (double v : s) s_max = std::max(s_max, v);
  std::vector<double> cs, cy;
  const int n = 200;
  for (int k = 0; k <= n; ++k) {
    const double v = s_star + (1.1 * s_max - s_star) * k / n;
    cs.push_back(v);
    cy.push_back(k == 0 ? 0.0 : rate(v));
  }
  io::write_table(out.file("curve_" + tag + ".dat"), {"sigma_over_p", "gd_over_sqrtT"}, {cs, cy}, out.header_lines());
}

}  // namespace

void write_stz_tables(const FigureOutput& out, const std::string& tag, const StzShearAnalysis& a) {
  const theory::StzFit& f = a.fit;
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;
  for (const auto& [name, v] : fit_row(a)) names.push_back(name), values.push_back({v});
  io::write_table(out.file("fit_" + tag + ".dat"), names, values, out.header_lines());
  io::write_table(out.file("stz_shear_" + tag + ".dat"),
                  {"nu", "sigma_over_p", "sigma_over_p_err", "gd_over_sqrtT", "gd_over_sqrtT_err", "sigma_eff",
                   "residual", "sigma_over_p_on_curve", "T_over_p", "T_over_p_err", "T_over_p_balance",
                   "T_over_p_balance_err", "T_over_p_theory", "T_over_p_theory_err", "T_over_p_alpha_measured",
                   "T_over_p_means", "T_over_p_means_err", "sigma_over_p_means", "gd_over_sqrtT_means"},
                  {a.nu, a.s, a.s_err, a.y, a.y_err, f.sigma_eff, a.residual, a.s_on_curve, a.Tp, a.Tp_err,
                   a.Tp_balance, a.Tp_balance_err, a.Tp_theory, a.Tp_theory_err, a.Tp_alpha_measured, a.Tp_means,
                   a.Tp_means_err, a.s_means, a.y_means},
                  out.header_lines());
  write_curve(out, tag, f.s_star, a.s, [&f](double s) { return theory::stz_rate(f.p, s); });
}

void write_stz_edge(const FigureOutput& out, io::H5Writer& h5, const std::string& group, const std::string& tag,
                    const StzEdgeAnalysis& e) {
  const theory::StzLinearLimit& L = e.fit;
  const std::string g = group + "/fit";
  h5.attr(g, "model",
          "gd/sqrt(T) = a s - b / s, s = sigma/p: the STZ family's edge kappa -> 0 at fixed a = A kappa, b = A / zeta; "
          "simple-shear points only");
  h5.attr(g, "why", "the STZ fit found no minimum: " + e.why);
  h5.attr(g, "method",
          "weighted least squares of y s = -b + a s^2 (errors sigma s), sigma^2 = y_err^2 + (f'(s) s_err)^2 iterated "
          "to a fixed point; b >= 0");
  h5.attr(g, "mu", e.mu);
  const std::vector<std::pair<std::string, double>> row = {
      {"mu", e.mu}, {"a", L.a}, {"a_err", L.a_err}, {"b", L.b}, {"b_err", L.b_err}, {"cov_ab", L.cov_ab},
      {"chi2", L.chi2}, {"dof", static_cast<double>(L.dof)}, {"p_value", L.p_value}, {"s_star", L.s_star},
      {"s_star_err", L.s_star_err}, {"points", static_cast<double>(e.s.size())}};
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;
  for (const auto& [name, v] : row) {
    if (name != "mu") h5.attr(g, name, v);
    names.push_back(name), values.push_back({v});
  }
  for (const auto& [name, v] : {std::pair{"nu", &e.nu}, {"sigma_over_p", &e.s}, {"sigma_over_p_err", &e.s_err},
                                {"gd_over_sqrtT", &e.y}, {"gd_over_sqrtT_err", &e.y_err}, {"residual", &e.residual},
                                {"sigma_over_p_on_curve", &e.s_on_curve}})
    h5.dataset(group + "/" + name, *v);
  io::write_table(out.file("edge_fit_" + tag + ".dat"), names, values, out.header_lines());
  // The first five columns are stz_shear's of write_stz_tables: the plot reads either.
  io::write_table(out.file("stz_shear_" + tag + ".dat"),
                  {"nu", "sigma_over_p", "sigma_over_p_err", "gd_over_sqrtT", "gd_over_sqrtT_err", "residual",
                   "sigma_over_p_on_curve"},
                  {e.nu, e.s, e.s_err, e.y, e.y_err, e.residual, e.s_on_curve}, out.header_lines());
  write_curve(out, tag, L.s_star, e.s, [&L](double s) { return theory::stz_edge_rate(L, s); });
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

}  // namespace cdrheo::app
