#include "theory/stz.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace cdrheo::theory {

namespace {

// sinh and cosh overflow near 710; the branch is refused well before.
constexpr double kMaxArgument = 600.0;

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

void check_params(const StzParams& p) {
  if (!positive_finite(p.A) || !positive_finite(p.kappa) || !positive_finite(p.zeta))
    throw Error("STZ parameters A, kappa, zeta must be positive and finite");
}

void check_ratio(const StzParams& p, double s) {
  if (!positive_finite(s)) throw Error("STZ relation needs a positive finite stress ratio sigma/p");
  if (p.kappa * s > kMaxArgument) throw Error("STZ relation: kappa sigma/p beyond " + std::to_string(kMaxArgument));
}

// The fit works in (A, kappa, c = 1/zeta): f = A [sinh(kappa s) - c cosh(kappa s) / s].
// c = 0 (zeta = infinity, no yield stress) is then an ordinary point of the
// parameter space, which the data may approach (zeta itself would run off).
struct Raw {
  double A, kappa, c;
};

double raw_rate(const Raw& p, double s) {
  const double ks = p.kappa * s;
  return p.A * (std::sinh(ks) - p.c * std::cosh(ks) / s);
}

double raw_rate_ds(const Raw& p, double s) {
  const double ks = p.kappa * s, sh = std::sinh(ks), ch = std::cosh(ks);
  return p.A * (p.kappa * ch - p.c * p.kappa * sh / s + p.c * ch / (s * s));
}

Vec3 raw_grad(const Raw& p, double s) {
  const double ks = p.kappa * s, sh = std::sinh(ks), ch = std::cosh(ks);
  return {sh - p.c * ch / s, p.A * (s * ch - p.c * sh), -p.A * ch / s};
}

// GSL reports errors through a handler that aborts by default; inside this
// file every status is checked and turned into cdrheo::Error instead.
struct GslHandlerOff {
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  ~GslHandlerOff() { gsl_set_error_handler(old); }
};

// Root of a continuous g with g(lo) < 0 < g(hi), by Brent's method.
double brent_root(const std::function<double(double)>& g, double lo, double hi, const char* what) {
  GslHandlerOff guard;
  gsl_function F;
  F.function = [](double x, void* ctx) { return (*static_cast<const std::function<double(double)>*>(ctx))(x); };
  F.params = const_cast<std::function<double(double)>*>(&g);
  gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  int status = gsl_root_fsolver_set(solver, &F, lo, hi);
  double root = lo;
  bool done = false;
  for (int it = 0; status == GSL_SUCCESS && !done && it < 200; ++it) {
    status = gsl_root_fsolver_iterate(solver);
    if (status != GSL_SUCCESS) break;
    root = gsl_root_fsolver_root(solver);
    const int test =
        gsl_root_test_interval(gsl_root_fsolver_x_lower(solver), gsl_root_fsolver_x_upper(solver), 0.0, 1e-14);
    done = test == GSL_SUCCESS || g(root) == 0;
  }
  if (status == GSL_SUCCESS && !done) status = GSL_EMAXITER;
  gsl_root_fsolver_free(solver);
  if (status != GSL_SUCCESS) throw Error(std::string(what) + ": root finding failed (" + gsl_strerror(status) + ")");
  return root;
}

// Smallest hi = lo + step * 2^k with g(hi) > 0 (g increasing), within the
// range where sinh/cosh are finite.
double bracket_above(const std::function<double(double)>& g, double lo, double step, double max, const char* what) {
  double hi = lo + step;
  while (!(g(hi) > 0)) {
    step *= 2;
    hi = lo + step;
    if (hi > max) throw Error(std::string(what) + ": no root below kappa sigma/p = " + std::to_string(kMaxArgument));
  }
  return hi;
}

}  // namespace

double stz_rate(const StzParams& p, double s) {
  check_params(p);
  check_ratio(p, s);
  return raw_rate({p.A, p.kappa, 1.0 / p.zeta}, s);
}

double stz_rate_ds(const StzParams& p, double s) {
  check_params(p);
  check_ratio(p, s);
  return raw_rate_ds({p.A, p.kappa, 1.0 / p.zeta}, s);
}

Vec3 stz_rate_grad(const StzParams& p, double s) {
  check_params(p);
  check_ratio(p, s);
  Vec3 g = raw_grad({p.A, p.kappa, 1.0 / p.zeta}, s);
  g[2] *= -1.0 / (p.zeta * p.zeta);  // d c / d zeta
  return g;
}

double stz_yield_ratio(const StzParams& p) {
  check_params(p);
  // g(s) = zeta s tanh(kappa s) - 1 rises monotonically from -1 at s = 0.
  const std::function<double(double)> g = [&p](double s) { return p.zeta * s * std::tanh(p.kappa * s) - 1.0; };
  const double max = kMaxArgument / p.kappa;
  const double hi = bracket_above(g, 0.0, std::min(max / 2, 1.0 / p.zeta + 1.0 / std::sqrt(p.zeta * p.kappa)), max,
                                  "STZ stability limit");
  return brent_root(g, 0.0, hi, "STZ stability limit");
}

Vec3 stz_yield_ratio_grad(const StzParams& p) {
  const double s = stz_yield_ratio(p), t = std::tanh(p.kappa * s), sech2 = 1.0 - t * t;
  // Implicit differentiation of g(s*; kappa, zeta) = 0.
  const double g_s = p.zeta * t + p.zeta * p.kappa * s * sech2;
  const double g_kappa = p.zeta * s * s * sech2, g_zeta = s * t;
  return {0.0, -g_kappa / g_s, -g_zeta / g_s};
}

double stz_repose_angle(const StzParams& p) { return std::atan(stz_yield_ratio(p)); }

double stz_stress_ratio(const StzParams& p, double rate) {
  check_params(p);
  if (!std::isfinite(rate) || rate < 0) throw Error("STZ inverse needs a finite rate gd/sqrt(T) >= 0");
  const double lo = stz_yield_ratio(p);
  if (rate == 0) return lo;
  const std::function<double(double)> g = [&p, rate](double s) { return stz_rate(p, s) - rate; };
  if (g(lo) >= 0) return lo;  // rate below the round-off of f(s*) = 0
  const double max = kMaxArgument / p.kappa;
  const double hi = bracket_above(g, lo, std::min(lo, (max - lo) / 2), max, "STZ inverse");
  return brent_root(g, lo, hi, "STZ inverse");
}

double stz_residual(const StzParams& p, double s, double s_err, double y, double y_err) {
  const double slope = stz_rate_ds(p, s) * s_err;
  const double sigma = std::sqrt(y_err * y_err + slope * slope);
  if (!(sigma > 0) || !std::isfinite(sigma) || !std::isfinite(y)) throw Error("STZ residual needs finite errors, not both zero");
  return (y - stz_rate(p, s)) / sigma;
}

double propagate(const Mat3& cov, const Vec3& g) {
  double v = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v += g[i] * cov[i][j] * g[j];
  return v;
}

namespace {

void check_data(const StzData& d) {
  const std::size_t n = d.s.size();
  if (d.s_err.size() != n || d.y.size() != n || d.y_err.size() != n)
    throw Error("STZ fit: sigma/p, gd/sqrt(T) and their errors differ in length");
  if (n < 4) throw Error("STZ fit needs at least 4 points (3 parameters), got " + std::to_string(n));
  for (std::size_t k = 0; k < n; ++k) {
    if (!positive_finite(d.s[k]) || !positive_finite(d.y[k]))
      throw Error("STZ fit: point " + std::to_string(k) + " has a non-positive or non-finite sigma/p or gd/sqrt(T)");
    if (!positive_finite(d.y_err[k]) || !std::isfinite(d.s_err[k]) || d.s_err[k] < 0)
      throw Error("STZ fit: point " + std::to_string(k) + " needs a positive gd/sqrt(T) error and a finite sigma/p error >= 0");
  }
}

// Weighted linear least squares of y = A sinh(kappa s) - B cosh(kappa s)/s
// at fixed kappa; chi2 = +inf when A is not positive.
double linear_start(const StzData& d, double kappa, double& A, double& B) {
  double saa = 0, sab = 0, sbb = 0, say = 0, sby = 0, syy = 0;
  for (std::size_t k = 0; k < d.s.size(); ++k) {
    const double w = 1.0 / (d.y_err[k] * d.y_err[k]);
    const double a = std::sinh(kappa * d.s[k]), b = -std::cosh(kappa * d.s[k]) / d.s[k];
    saa += w * a * a, sab += w * a * b, sbb += w * b * b;
    say += w * a * d.y[k], sby += w * b * d.y[k], syy += w * d.y[k] * d.y[k];
  }
  const double det = saa * sbb - sab * sab;
  if (!(std::abs(det) > 0)) return std::numeric_limits<double>::infinity();
  A = (sbb * say - sab * sby) / det;
  B = (saa * sby - sab * say) / det;
  if (!(A > 0)) return std::numeric_limits<double>::infinity();
  return syy - 2 * (A * say + B * sby) + A * A * saa + 2 * A * B * sab + B * B * sbb;
}

Raw starting_values(const StzData& d) {
  double s_max = 0;
  for (double s : d.s) s_max = std::max(s_max, s);
  double best = std::numeric_limits<double>::infinity();
  Raw p0{};
  // kappa s_max from 0.01 to 50 (log grid): covers nearly linear to strongly exponential branches.
  for (int i = 0; i <= 400; ++i) {
    const double kappa = 0.01 / s_max * std::pow(5000.0, i / 400.0);
    double A = 0, B = 0;
    const double chi2 = linear_start(d, kappa, A, B);
    if (chi2 < best) best = chi2, p0 = {A, kappa, B / A};
  }
  if (!std::isfinite(best)) throw Error("STZ fit: no starting point with positive A (data do not rise with sigma/p)");
  return p0;
}

struct FitContext {
  const StzData* d;
  const std::vector<double>* sigma;
};

Raw params_of(const gsl_vector* x) { return {gsl_vector_get(x, 0), gsl_vector_get(x, 1), gsl_vector_get(x, 2)}; }

// A and kappa positive, c finite (its sign is the data's verdict on a yield stress).
bool usable(const Raw& p, const StzData& d) {
  if (!positive_finite(p.A) || !positive_finite(p.kappa) || !std::isfinite(p.c)) return false;
  for (double s : d.s)
    if (p.kappa * s > kMaxArgument) return false;
  return true;
}

int residuals(const gsl_vector* x, void* ctx, gsl_vector* f) {
  const auto& c = *static_cast<FitContext*>(ctx);
  const Raw p = params_of(x);
  if (!usable(p, *c.d)) return GSL_EDOM;  // the trust region retries a smaller step
  for (std::size_t k = 0; k < c.d->s.size(); ++k)
    gsl_vector_set(f, k, (raw_rate(p, c.d->s[k]) - c.d->y[k]) / (*c.sigma)[k]);
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* x, void* ctx, gsl_matrix* J) {
  const auto& c = *static_cast<FitContext*>(ctx);
  const Raw p = params_of(x);
  if (!usable(p, *c.d)) return GSL_EDOM;
  for (std::size_t k = 0; k < c.d->s.size(); ++k) {
    const Vec3 g = raw_grad(p, c.d->s[k]);
    for (int j = 0; j < 3; ++j) gsl_matrix_set(J, k, j, g[j] / (*c.sigma)[k]);
  }
  return GSL_SUCCESS;
}

// One weighted fit with fixed per-point sigma; returns the parameters, the
// covariance and chi2.
Raw inner_fit(const StzData& d, const std::vector<double>& sigma, const Raw& start, Mat3& cov, double& chi2,
                    int& iterations) {
  const std::size_t n = d.s.size();
  FitContext ctx{&d, &sigma};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residuals;
  fdf.df = jacobian;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = 3;
  fdf.params = &ctx;
  gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
  fp.scale = gsl_multifit_nlinear_scale_more;  // invariant to the very different parameter scales
  gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, 3);
  gsl_vector* x0 = gsl_vector_alloc(3);
  gsl_vector_set(x0, 0, start.A);
  gsl_vector_set(x0, 1, start.kappa);
  gsl_vector_set(x0, 2, start.c);
  int status = gsl_multifit_nlinear_init(x0, &fdf, w);
  int info = 0;
  if (status == GSL_SUCCESS) status = gsl_multifit_nlinear_driver(500, 1e-10, 1e-10, 1e-10, nullptr, nullptr, &info, w);
  // GSL returns GSL_EMAXITER when not even the first step lowers the cost:
  // the start (the previous effective-variance solution) is then already the
  // minimum, which the gradient J^T r (relative to chi2) confirms.
  if (status == GSL_EMAXITER && gsl_multifit_nlinear_niter(w) <= 1) {
    const gsl_matrix* J = gsl_multifit_nlinear_jac(w);
    const gsl_vector* r = gsl_multifit_nlinear_residual(w);
    double cost = 0, g_max = 0;
    gsl_blas_ddot(r, r, &cost);
    for (std::size_t j = 0; j < 3; ++j) {
      double g = 0;
      for (std::size_t k = 0; k < n; ++k) g += gsl_matrix_get(J, k, j) * gsl_vector_get(r, k);
      g_max = std::max(g_max, std::abs(g * gsl_vector_get(x0, j)));
    }
    if (g_max <= 1e-6 * std::max(cost, 1.0)) status = GSL_SUCCESS;
  }
  Raw p{};
  gsl_matrix* C = gsl_matrix_alloc(3, 3);
  if (status == GSL_SUCCESS) {
    p = params_of(gsl_multifit_nlinear_position(w));
    iterations = static_cast<int>(gsl_multifit_nlinear_niter(w));
    const gsl_vector* r = gsl_multifit_nlinear_residual(w);
    gsl_blas_ddot(r, r, &chi2);
    status = gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, C);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) cov[i][j] = gsl_matrix_get(C, i, j);
  }
  gsl_matrix_free(C);
  gsl_vector_free(x0);
  gsl_multifit_nlinear_free(w);
  if (status != GSL_SUCCESS) throw Error(std::string("STZ fit did not converge (") + gsl_strerror(status) + ")");
  return p;
}

}  // namespace

StzFit fit_stz(const StzData& d) {
  check_data(d);
  GslHandlerOff guard;
  const std::size_t n = d.s.size();
  StzFit fit;
  fit.dof = static_cast<int>(n) - 3;
  Raw p = starting_values(d);
  std::vector<double> sigma(d.y_err);
  Mat3 cov{};
  bool converged = false;
  for (int outer = 1; outer <= 100 && !converged; ++outer) {
    for (std::size_t k = 0; k < n; ++k) {
      const double slope = raw_rate_ds(p, d.s[k]) * d.s_err[k];
      sigma[k] = std::sqrt(d.y_err[k] * d.y_err[k] + slope * slope);
    }
    const Raw q = inner_fit(d, sigma, p, cov, fit.chi2, fit.inner_iterations);
    if (!usable(q, d)) throw Error("STZ fit left the physical region (A and kappa must be positive)");
    // Settled when no parameter moves by more than 1e-6 of its standard error.
    const double moved[3] = {q.A - p.A, q.kappa - p.kappa, q.c - p.c};
    converged = outer > 1;
    for (int i = 0; i < 3; ++i) converged = converged && std::abs(moved[i]) <= 1e-6 * std::sqrt(std::abs(cov[i][i]));
    p = q;
    fit.outer_iterations = outer;
  }
  if (!converged) throw Error("STZ fit: the effective variances did not settle in 100 iterations");
  for (int i = 0; i < 3; ++i)
    if (!(cov[i][i] > 0) || !std::isfinite(cov[i][i]))
      throw Error("STZ fit: singular covariance (parameters not determined by the data)");
  fit.inv_zeta = p.c;
  fit.inv_zeta_err = std::sqrt(cov[2][2]);
  fit.cov_inv_zeta = cov;
  if (!(p.c > 0))
    throw Error("STZ fit: best 1/zeta = " + std::to_string(p.c) + " +- " + std::to_string(fit.inv_zeta_err) +
                " is not positive: the points show no yield stress");
  fit.p = {p.A, p.kappa, 1.0 / p.c};
  fit.sigma_eff = sigma;
  // (A, kappa, zeta) covariance by the delta method, d zeta / d c = -1/c^2.
  const double jac[3] = {1.0, 1.0, -1.0 / (p.c * p.c)};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) fit.cov[i][j] = jac[i] * cov[i][j] * jac[j];
  for (int i = 0; i < 3; ++i) fit.err[i] = std::sqrt(fit.cov[i][i]);
  fit.s_star = stz_yield_ratio(fit.p);
  fit.s_star_err = std::sqrt(propagate(fit.cov, stz_yield_ratio_grad(fit.p)));
  fit.theta_star = std::atan(fit.s_star);
  fit.theta_star_err = fit.s_star_err / (1 + fit.s_star * fit.s_star);
  return fit;
}

}  // namespace cdrheo::theory
