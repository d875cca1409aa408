#include "theory/stz_linear_limit.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "theory/line_fit.hpp"

namespace cdrheo::theory {

namespace {

// One weighted fit at fixed errors sigma. Multiplied by s, y = a s - b / s is
// the straight line y s = -b + a s^2 with errors sigma s (the same residuals),
// so b free is fit_line's; b held at 0 leaves y = a s, closed form.
StzLinearLimit solve(const StzData& d, const std::vector<double>& sigma, bool b_free) {
  StzLinearLimit r;
  const std::size_t n = d.s.size();
  if (b_free) {
    std::vector<double> x(n), ys(n), e(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = d.s[k] * d.s[k], ys[k] = d.y[k] * d.s[k], e[k] = sigma[k] * d.s[k];
    const LineFit L = fit_line(x, ys, e);
    r.a = L.c1, r.a_err = L.c1_err, r.b = -L.c0, r.b_err = L.c0_err, r.cov_ab = -L.cov01, r.chi2 = L.chi2, r.dof = L.dof;
    return r;
  }
  double sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double w = 1.0 / (sigma[k] * sigma[k]);
    sxx += w * d.s[k] * d.s[k], sxy += w * d.s[k] * d.y[k];
  }
  r.a = sxy / sxx, r.a_err = std::sqrt(1.0 / sxx);
  for (std::size_t k = 0; k < n; ++k) r.chi2 += std::pow((d.y[k] - r.a * d.s[k]) / sigma[k], 2);
  r.dof = static_cast<int>(n) - 1;
  return r;
}

// The effective variances y_err^2 + (f'(s) s_err)^2, f' = a + b / s^2,
// iterated at the current (a, b) until they stop moving them.
StzLinearLimit effective_variance_solve(const StzData& d, bool b_free) {
  std::vector<double> sigma = d.y_err;
  StzLinearLimit r = solve(d, sigma, b_free);
  for (int it = 0; it < 100; ++it) {
    for (std::size_t k = 0; k < d.s.size(); ++k)
      sigma[k] = std::hypot(d.y_err[k], (r.a + r.b / (d.s[k] * d.s[k])) * d.s_err[k]);
    const StzLinearLimit next = solve(d, sigma, b_free);
    const bool settled = std::abs(next.a - r.a) <= 1e-9 * r.a_err && std::abs(next.b - r.b) <= 1e-9 * r.b_err;
    r = next;
    if (settled) break;
  }
  return r;
}

}  // namespace

StzLinearLimit fit_stz_linear_limit(const StzData& d) {
  const std::size_t n = d.s.size();
  if (n < 3) throw Error("STZ linear limit needs at least 3 points, got " + std::to_string(n));
  if (d.s_err.size() != n || d.y.size() != n || d.y_err.size() != n)
    throw Error("STZ linear limit: sigma/p, gd/sqrt(T) and their errors differ in length");
  for (std::size_t k = 0; k < n; ++k)
    if (!(d.s[k] > 0) || !std::isfinite(d.s[k]) || !std::isfinite(d.y[k]) || !(d.y_err[k] > 0) || !(d.s_err[k] >= 0))
      throw Error("STZ linear limit: point " + std::to_string(k) +
                  " needs a positive sigma/p, a finite gd/sqrt(T), a positive error on it and one >= 0 on sigma/p");
  StzLinearLimit r = effective_variance_solve(d, true);
  if (r.b < 0) r = effective_variance_solve(d, false);
  if (!(r.a > 0)) throw Error("STZ linear limit: gd/sqrt(T) does not rise with sigma/p (a <= 0)");
  r.s_star = std::sqrt(r.b / r.a);
  // ln s* = (ln b - ln a) / 2: its variance from that of (a, b).
  if (r.b > 0)
    r.s_star_err = r.s_star / 2 *
                   std::sqrt(std::max(0.0, std::pow(r.b_err / r.b, 2) + std::pow(r.a_err / r.a, 2) -
                                               2 * r.cov_ab / (r.a * r.b)));
  r.p_value = gsl_cdf_chisq_Q(r.chi2, r.dof);
  return r;
}

double stz_edge_rate(const StzLinearLimit& L, double s) { return L.a * s - L.b / s; }

double stz_edge_stress_ratio(const StzLinearLimit& L, double rate) {
  if (!(rate >= 0) || !std::isfinite(rate))
    throw Error("STZ edge: the inverse needs a finite rate >= 0, got " + std::to_string(rate));
  return (rate + std::sqrt(rate * rate + 4 * L.a * L.b)) / (2 * L.a);
}

double stz_edge_residual(const StzLinearLimit& L, double s, double s_err, double y, double y_err) {
  return (y - stz_edge_rate(L, s)) / std::hypot(y_err, (L.a + L.b / (s * s)) * s_err);
}

}  // namespace cdrheo::theory
