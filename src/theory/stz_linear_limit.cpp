#include "theory/stz_linear_limit.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "base/error.hpp"

namespace cdrheo::theory {

namespace {

// One weighted solve of y = a s - b / s (b_free: both; else b = 0), weights 1 / sigma^2.
StzLinearLimit solve(const StzData& d, const std::vector<double>& sigma, bool b_free) {
  double saa = 0, sab = 0, sbb = 0, ya = 0, yb = 0;
  for (std::size_t k = 0; k < d.s.size(); ++k) {
    const double w = 1.0 / (sigma[k] * sigma[k]), xa = d.s[k], xb = -1.0 / d.s[k];
    saa += w * xa * xa, sab += w * xa * xb, sbb += w * xb * xb;
    ya += w * xa * d.y[k], yb += w * xb * d.y[k];
  }
  StzLinearLimit r;
  if (b_free) {
    const double det = saa * sbb - sab * sab;
    if (!(det > 0)) throw Error("STZ linear limit: the points do not determine a and b");
    r.a = (sbb * ya - sab * yb) / det;
    r.b = (saa * yb - sab * ya) / det;
    r.a_err = std::sqrt(sbb / det);
    r.b_err = std::sqrt(saa / det);
  } else {
    r.a = ya / saa;
    r.a_err = std::sqrt(1.0 / saa);
  }
  for (std::size_t k = 0; k < d.s.size(); ++k) {
    const double res = (d.y[k] - (r.a * d.s[k] - r.b / d.s[k])) / sigma[k];
    r.chi2 += res * res;
  }
  r.dof = static_cast<int>(d.s.size()) - (b_free ? 2 : 1);
  return r;
}

StzLinearLimit effective_variance_solve(const StzData& d, bool b_free) {
  std::vector<double> sigma = d.y_err;
  StzLinearLimit r = solve(d, sigma, b_free);
  for (int it = 0; it < 100; ++it) {
    for (std::size_t k = 0; k < d.s.size(); ++k) {
      const double slope = (r.a + r.b / (d.s[k] * d.s[k])) * d.s_err[k];
      sigma[k] = std::sqrt(d.y_err[k] * d.y_err[k] + slope * slope);
    }
    const StzLinearLimit next = solve(d, sigma, b_free);
    const bool settled = std::abs(next.a - r.a) <= 1e-9 * r.a_err && std::abs(next.b - r.b) <= 1e-9 * (r.b_err + 1e-300);
    r = next;
    if (settled) break;
  }
  return r;
}

}  // namespace

StzLinearLimit fit_stz_linear_limit(const StzData& d) {
  if (d.s.size() < 3) throw Error("STZ linear limit needs at least 3 points, got " + std::to_string(d.s.size()));
  StzLinearLimit r = effective_variance_solve(d, true);
  if (r.b < 0) r = effective_variance_solve(d, false);
  if (!(r.a > 0)) throw Error("STZ linear limit: gd/sqrt(T) does not rise with sigma/p (a <= 0)");
  r.s_star = std::sqrt(r.b / r.a);
  return r;
}

}  // namespace cdrheo::theory
