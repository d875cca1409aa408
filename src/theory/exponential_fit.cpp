#include "theory/exponential_fit.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>

#include <cmath>

#include "base/error.hpp"

namespace cdrheo::theory {

ExponentialFit fit_exponential(const std::vector<double>& x, const std::vector<double>& y,
                               const std::vector<double>& sigma_y) {
  if (x.size() != y.size() || y.size() != sigma_y.size()) throw Error("exponential fit: inputs differ in length");
  std::vector<double> lx, ly, w;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!(y[k] > 0) || !(sigma_y[k] > 0) || !std::isfinite(y[k]) || !std::isfinite(sigma_y[k])) continue;
    lx.push_back(x[k]);
    ly.push_back(std::log(y[k]));
    const double s = sigma_y[k] / y[k];
    w.push_back(1.0 / (s * s));
  }
  if (lx.size() < 3) throw Error("exponential fit needs at least 3 points with positive values and errors");
  double c0, c1, cov00, cov01, cov11, chi2;
  gsl_fit_wlinear(lx.data(), 1, w.data(), 1, ly.data(), 1, lx.size(), &c0, &c1, &cov00, &cov01, &cov11, &chi2);
  ExponentialFit f;
  f.a = std::exp(c0);
  f.a_err = f.a * std::sqrt(cov00);
  f.b = c1;
  f.b_err = std::sqrt(cov11);
  f.cov_ln_a_b = cov01;
  f.chi2 = chi2;
  f.dof = static_cast<int>(lx.size()) - 2;
  f.p_value = gsl_cdf_chisq_Q(chi2, f.dof);
  return f;
}

}  // namespace cdrheo::theory
