#include "theory/stz.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <string>

#include "base/error.hpp"

namespace cdrheo::theory {

namespace {

// sinh and cosh overflow near 710; the branch is refused well before.
constexpr double kMaxArgument = 600.0;

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

// zeta = +infinity is the model without yield stress (c = 0).
void check_params(const StzParams& p) {
  if (!positive_finite(p.A) || !positive_finite(p.kappa) || !(p.zeta > 0))
    throw Error("STZ parameters A, kappa must be positive and finite, zeta positive (infinity: no yield stress)");
}

bool no_yield_stress(const StzParams& p) { return std::isinf(p.zeta); }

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

// Root of a continuous g with g(lo) < 0 < g(hi), by Brent's method, to a
// bracket of relative width rel_tol. An exception thrown by g must not
// unwind through GSL's C frames: it is caught, GSL sees a NaN (and stops),
// and the exception is rethrown here.
double brent_root(const std::function<double(double)>& g, double lo, double hi, const char* what,
                  double rel_tol = 1e-14) {
  GslHandlerOff guard;
  struct Callback {
    const std::function<double(double)>* g;
    std::exception_ptr error;
  } cb{&g, nullptr};
  gsl_function F;
  F.function = [](double x, void* ctx) {
    auto& c = *static_cast<Callback*>(ctx);
    try {
      return (*c.g)(x);
    } catch (...) {
      c.error = std::current_exception();
      return std::numeric_limits<double>::quiet_NaN();
    }
  };
  F.params = &cb;
  gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  int status = gsl_root_fsolver_set(solver, &F, lo, hi);
  double root = lo;
  bool done = false;
  for (int it = 0; status == GSL_SUCCESS && !done && it < 200; ++it) {
    status = gsl_root_fsolver_iterate(solver);
    if (status != GSL_SUCCESS) break;
    root = gsl_root_fsolver_root(solver);
    const int test =
        gsl_root_test_interval(gsl_root_fsolver_x_lower(solver), gsl_root_fsolver_x_upper(solver), 0.0, rel_tol);
    done = test == GSL_SUCCESS || F.function(root, &cb) == 0;
  }
  if (status == GSL_SUCCESS && !done) status = GSL_EMAXITER;
  gsl_root_fsolver_free(solver);
  if (cb.error) std::rethrow_exception(cb.error);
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
  if (no_yield_stress(p)) return 0.0;  // every s > 0 flows
  // g(s) = zeta s tanh(kappa s) - 1 rises monotonically from -1 at s = 0.
  const std::function<double(double)> g = [&p](double s) { return p.zeta * s * std::tanh(p.kappa * s) - 1.0; };
  const double max = kMaxArgument / p.kappa;
  const double hi = bracket_above(g, 0.0, std::min(max / 2, 1.0 / p.zeta + 1.0 / std::sqrt(p.zeta * p.kappa)), max,
                                  "STZ stability limit");
  return brent_root(g, 0.0, hi, "STZ stability limit");
}

Vec3 stz_yield_ratio_grad(const StzParams& p) {
  const double s = stz_yield_ratio(p), t = std::tanh(p.kappa * s), sech2 = 1.0 - t * t;
  // s* ~ 1/sqrt(zeta kappa) for large zeta: both derivatives vanish at infinity.
  if (no_yield_stress(p)) return {0.0, 0.0, 0.0};
  // Implicit differentiation of g(s*; kappa, zeta) = 0.
  const double g_s = p.zeta * t + p.zeta * p.kappa * s * sech2;
  const double g_kappa = p.zeta * s * s * sech2, g_zeta = s * t;
  return {0.0, -g_kappa / g_s, -g_zeta / g_s};
}

double stz_repose_angle(const StzParams& p) { return std::atan(stz_yield_ratio(p)); }

double stz_stress_ratio(const StzParams& p, double rate) {
  check_params(p);
  if (!std::isfinite(rate) || rate < 0) throw Error("STZ inverse needs a finite rate gd/sqrt(T) >= 0");
  if (no_yield_stress(p)) {  // f = A sinh(kappa s), inverted in closed form
    const double s = std::asinh(rate / p.A) / p.kappa;
    if (p.kappa * s > kMaxArgument) throw Error("STZ inverse: no root below kappa sigma/p = " + std::to_string(kMaxArgument));
    return s;
  }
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

// A free c, or c held at a value: the boundary fit (c = 0) and the profile.
struct CSpec {
  bool free = true;
  double fixed = 0;
  int n_params() const { return free ? 3 : 2; }
};

// Weighted linear least squares at fixed kappa, ignoring the sigma/p errors.
// c free: y = A sinh(kappa s) - B cosh(kappa s)/s, c = B/A; c fixed:
// y = A [sinh(kappa s) - c cosh(kappa s)/s]. chi2 = +inf when A is not positive.
double linear_start(const StzData& d, double kappa, const CSpec& c, Raw& out) {
  double saa = 0, sab = 0, sbb = 0, say = 0, sby = 0, syy = 0;
  for (std::size_t k = 0; k < d.s.size(); ++k) {
    const double w = 1.0 / (d.y_err[k] * d.y_err[k]);
    const double sh = std::sinh(kappa * d.s[k]), ch = std::cosh(kappa * d.s[k]) / d.s[k];
    const double a = c.free ? sh : sh - c.fixed * ch, b = -ch;
    saa += w * a * a, sab += w * a * b, sbb += w * b * b;
    say += w * a * d.y[k], sby += w * b * d.y[k], syy += w * d.y[k] * d.y[k];
  }
  const double inf = std::numeric_limits<double>::infinity();
  if (!c.free) {
    if (!(saa > 0)) return inf;
    const double A = say / saa;
    if (!(A > 0)) return inf;
    out = {A, kappa, c.fixed};
    return syy - A * say;
  }
  const double det = saa * sbb - sab * sab;
  if (!(std::abs(det) > 0)) return inf;
  const double A = (sbb * say - sab * sby) / det;
  const double B = (saa * sby - sab * say) / det;
  if (!(A > 0)) return inf;
  out = {A, kappa, B / A};
  return syy - 2 * (A * say + B * sby) + A * A * saa + 2 * A * B * sab + B * B * sbb;
}

Raw starting_values(const StzData& d, const CSpec& c) {
  double s_max = 0;
  for (double s : d.s) s_max = std::max(s_max, s);
  double best = std::numeric_limits<double>::infinity();
  Raw p0{};
  // kappa s_max from 0.01 to 50 (log grid): covers nearly linear to strongly exponential branches.
  for (int i = 0; i <= 400; ++i) {
    const double kappa = 0.01 / s_max * std::pow(5000.0, i / 400.0);
    Raw q{};
    const double chi2 = linear_start(d, kappa, c, q);
    if (chi2 < best) best = chi2, p0 = q;
  }
  if (!std::isfinite(best)) throw Error("STZ fit: no starting point with positive A (data do not rise with sigma/p)");
  return p0;
}

struct FitContext {
  const StzData* d;
  const std::vector<double>* sigma;
  CSpec c;
};

Raw params_of(const gsl_vector* x, const CSpec& c) {
  return {gsl_vector_get(x, 0), gsl_vector_get(x, 1), c.free ? gsl_vector_get(x, 2) : c.fixed};
}

// A and kappa positive, c finite (its sign is the data's verdict on a yield stress).
bool usable(const Raw& p, const StzData& d) {
  if (!positive_finite(p.A) || !positive_finite(p.kappa) || !std::isfinite(p.c)) return false;
  for (double s : d.s)
    if (p.kappa * s > kMaxArgument) return false;
  return true;
}

int residuals(const gsl_vector* x, void* ctx, gsl_vector* f) {
  const auto& c = *static_cast<FitContext*>(ctx);
  const Raw p = params_of(x, c.c);
  if (!usable(p, *c.d)) return GSL_EDOM;  // the trust region retries a smaller step
  for (std::size_t k = 0; k < c.d->s.size(); ++k)
    gsl_vector_set(f, k, (raw_rate(p, c.d->s[k]) - c.d->y[k]) / (*c.sigma)[k]);
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* x, void* ctx, gsl_matrix* J) {
  const auto& c = *static_cast<FitContext*>(ctx);
  const Raw p = params_of(x, c.c);
  if (!usable(p, *c.d)) return GSL_EDOM;
  for (std::size_t k = 0; k < c.d->s.size(); ++k) {
    const Vec3 g = raw_grad(p, c.d->s[k]);
    for (int j = 0; j < c.c.n_params(); ++j) gsl_matrix_set(J, k, j, g[j] / (*c.sigma)[k]);
  }
  return GSL_SUCCESS;
}

// Iteration cap of one fit. Where the branch is nearly straight over the
// data (paper preset, mu = 0.4: A = 3.4 +- 6.3, kappa = 0.34 +- 0.61) the
// minimum lies in a long curved A-kappa valley that the trust region walks
// in small steps: 500 iterations stopped it with a Gauss-Newton decrement of
// 0.08 (chi2 45); with this cap it converges. Each iteration costs
// microseconds.
constexpr std::size_t kMaxIter = 20000;

// One weighted fit with fixed per-point sigma; returns the parameters, the
// covariance (zero in the row and column of a fixed c) and chi2.
Raw inner_fit(const StzData& d, const std::vector<double>& sigma, const Raw& start, const CSpec& cs, Mat3& cov,
              double& chi2, int& iterations) {
  const std::size_t n = d.s.size();
  const std::size_t np = static_cast<std::size_t>(cs.n_params());
  FitContext ctx{&d, &sigma, cs};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residuals;
  fdf.df = jacobian;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = np;
  fdf.params = &ctx;
  gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
  fp.scale = gsl_multifit_nlinear_scale_more;  // invariant to the very different parameter scales
  gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, np);
  gsl_vector* x0 = gsl_vector_alloc(np);
  const double start_values[3] = {start.A, start.kappa, start.c};
  for (std::size_t j = 0; j < np; ++j) gsl_vector_set(x0, j, start_values[j]);
  int status = gsl_multifit_nlinear_init(x0, &fdf, w);
  int info = 0;
  if (status == GSL_SUCCESS) status = gsl_multifit_nlinear_driver(kMaxIter, 1e-10, 1e-10, 1e-10, nullptr, nullptr, &info, w);
  // GSL returns GSL_EMAXITER when no step lowers the cost any more, on the
  // first iteration (the start, the previous effective-variance solution, is
  // already the minimum) or later (at the minimum to round-off, where the
  // step tests cannot pass). Accepted if the Gauss-Newton step from the
  // position would lower chi2 by at most 1e-9 of it: the decrement
  // g^T (J^T J)^-1 g, g = J^T r, is blind to the strong A-kappa correlation
  // that makes a plain gradient test fail at the minimum.
  if (status == GSL_EMAXITER) {
    const gsl_matrix* J = gsl_multifit_nlinear_jac(w);
    const gsl_vector* r = gsl_multifit_nlinear_residual(w);
    double cost = 0;
    gsl_blas_ddot(r, r, &cost);
    gsl_vector* g = gsl_vector_alloc(np);
    gsl_vector* Cg = gsl_vector_alloc(np);
    gsl_matrix* JtJ_inv = gsl_matrix_alloc(np, np);
    gsl_blas_dgemv(CblasTrans, 1.0, J, r, 0.0, g);
    double decrement = std::numeric_limits<double>::infinity();
    if (gsl_multifit_nlinear_covar(J, 0.0, JtJ_inv) == GSL_SUCCESS) {
      gsl_blas_dgemv(CblasNoTrans, 1.0, JtJ_inv, g, 0.0, Cg);
      gsl_blas_ddot(g, Cg, &decrement);
    }
    gsl_matrix_free(JtJ_inv);
    gsl_vector_free(Cg);
    gsl_vector_free(g);
    if (std::abs(decrement) <= 1e-9 * std::max(cost, 1.0)) status = GSL_SUCCESS;
  }
  Raw p{};
  cov = Mat3{};
  gsl_matrix* C = gsl_matrix_alloc(np, np);
  if (status == GSL_SUCCESS) {
    p = params_of(gsl_multifit_nlinear_position(w), cs);
    iterations = static_cast<int>(gsl_multifit_nlinear_niter(w));
    const gsl_vector* r = gsl_multifit_nlinear_residual(w);
    gsl_blas_ddot(r, r, &chi2);
    status = gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, C);
    for (std::size_t i = 0; i < np; ++i)
      for (std::size_t j = 0; j < np; ++j) cov[i][j] = gsl_matrix_get(C, i, j);
  }
  gsl_matrix_free(C);
  gsl_vector_free(x0);
  gsl_multifit_nlinear_free(w);
  if (status != GSL_SUCCESS)
    throw StzFitFailed(std::string("STZ fit did not converge (") + gsl_strerror(status) + ")");
  return p;
}

struct Solution {
  Raw p{};
  Mat3 cov{};
  double chi2 = 0;
  std::vector<double> sigma;  // effective errors of the last inner fit
  int outer = 0, inner = 0;
};

// Inner fits with the effective variances recomputed at the current solution
// until no free parameter moves by more than 1e-6 of its standard error.
Solution effective_variance_fit(const StzData& d, const CSpec& cs) {
  const std::size_t n = d.s.size();
  Solution sol;
  Raw p = starting_values(d, cs);
  sol.sigma = d.y_err;
  bool converged = false;
  for (int outer = 1; outer <= 100 && !converged; ++outer) {
    for (std::size_t k = 0; k < n; ++k) {
      const double slope = raw_rate_ds(p, d.s[k]) * d.s_err[k];
      sol.sigma[k] = std::sqrt(d.y_err[k] * d.y_err[k] + slope * slope);
    }
    const Raw q = inner_fit(d, sol.sigma, p, cs, sol.cov, sol.chi2, sol.inner);
    if (!usable(q, d)) throw Error("STZ fit left the physical region (A and kappa must be positive)");
    const double moved[3] = {q.A - p.A, q.kappa - p.kappa, q.c - p.c};
    converged = outer > 1;
    for (int i = 0; i < cs.n_params(); ++i)
      converged = converged && std::abs(moved[i]) <= 1e-6 * std::sqrt(std::abs(sol.cov[i][i]));
    p = q;
    sol.outer = outer;
  }
  if (!converged) throw Error("STZ fit: the effective variances did not settle in 100 iterations");
  for (int i = 0; i < cs.n_params(); ++i)
    if (!(sol.cov[i][i] > 0) || !std::isfinite(sol.cov[i][i]))
      throw Error("STZ fit: singular covariance (parameters not determined by the data)");
  sol.p = p;
  return sol;
}

// The weighted fit with the per-point errors held at sigma (no
// effective-variance update): c held at cs.fixed, or free.
Solution fixed_weight_fit(const StzData& d, const CSpec& cs, const std::vector<double>& sigma) {
  Solution sol;
  sol.sigma = sigma;
  sol.p = inner_fit(d, sigma, starting_values(d, cs), cs, sol.cov, sol.chi2, sol.inner);
  if (!usable(sol.p, d)) throw Error("STZ fit left the physical region (A and kappa must be positive)");
  return sol;
}

// 1.6448536^2: chi2 rise of a one-sided 95% limit on one parameter.
constexpr double kDeltaChi2Upper95 = 2.705543454095404;

// The upper limit lives on the chi2 surface S(c) = min over (A, kappa) of
// sum (y - f)^2 / sigma^2 with sigma the free fit's effective errors, held
// fixed: the surface whose curvature is the free fit's covariance, with its
// minimum exactly at the free c. (The effective-variance fixed point itself
// minimises no function: iterating the variances at each fixed c would give
// a profile whose minimum is not at the free c, and can dip below chi2(0)
// when the free c is slightly negative.) The limit is the c > c_ref where S
// rises 2.7055 above S(c_ref), c_ref = max(free c, 0) its minimum over
// c >= 0: bracketed from c_ref + step (doubling the step), then a Brent
// root. Coverage: for a true c away from 0 the usual one-sided 95% limit;
// for a negative free c the reference S(0) lies above the free minimum, so
// the limit is larger: conservative. Returns the fit at the limit.
Solution upper_limit(const StzData& d, const std::vector<double>& sigma, double c_ref, double step) {
  const auto chi2_at = [&d, &sigma](double c) { return fixed_weight_fit(d, {false, c}, sigma).chi2; };
  const double chi2_ref = chi2_at(c_ref);
  const auto excess = [&chi2_at, chi2_ref](double c) { return chi2_at(c) - chi2_ref - kDeltaChi2Upper95; };
  double lo = c_ref, hi = c_ref + step;
  for (int k = 0;; ++k) {
    const double e = excess(hi);
    if (e + kDeltaChi2Upper95 < -1e-6 * std::max(1.0, chi2_ref))
      throw Error("STZ fit: chi2 at 1/zeta = " + std::to_string(hi) +
                  " lies below its minimum over 1/zeta >= 0 (a second minimum)");
    if (e > 0) break;
    if (k == 60) throw Error("STZ fit: no 95% upper limit on 1/zeta (chi2 stays within 2.71 of its minimum)");
    lo = hi;
    step *= 2;
    hi = c_ref + step;
  }
  const double c_up = brent_root(excess, lo, hi, "STZ fit: 95% upper limit on 1/zeta", 1e-9);
  return fixed_weight_fit(d, {false, c_up}, sigma);
}

void check_profile_args(const StzData& d, double inv_zeta) {
  check_data(d);
  if (!std::isfinite(inv_zeta) || inv_zeta < 0) throw Error("STZ profile needs a finite 1/zeta >= 0");
}

}  // namespace

StzProfilePoint profile_stz(const StzData& d, double inv_zeta) {
  check_profile_args(d, inv_zeta);
  GslHandlerOff guard;
  const Solution sol = effective_variance_fit(d, {false, inv_zeta});
  return {sol.p.A, sol.p.kappa, inv_zeta, sol.chi2};
}

StzProfilePoint profile_stz(const StzData& d, double inv_zeta, const std::vector<double>& sigma) {
  check_profile_args(d, inv_zeta);
  if (sigma.size() != d.s.size()) throw Error("STZ profile: one error per point needed");
  for (double e : sigma)
    if (!positive_finite(e)) throw Error("STZ profile: errors must be positive and finite");
  GslHandlerOff guard;
  const Solution sol = fixed_weight_fit(d, {false, inv_zeta}, sigma);
  return {sol.p.A, sol.p.kappa, inv_zeta, sol.chi2};
}

StzFit fit_stz(const StzData& d) {
  check_data(d);
  GslHandlerOff guard;
  const int n = static_cast<int>(d.s.size());
  StzFit fit;
  const Solution free = effective_variance_fit(d, {});
  fit.inv_zeta_free = free.p.c;
  fit.inv_zeta_free_err = std::sqrt(free.cov[2][2]);
  // c <= 0 is outside the physical region: the constrained fit is at c = 0.
  const bool boundary = !(free.p.c > 0);
  const Solution sol = boundary ? effective_variance_fit(d, {false, 0.0}) : free;
  fit.region = boundary ? StzFitRegion::boundary : StzFitRegion::interior;
  fit.dof = n - (boundary ? 2 : 3);
  fit.chi2 = sol.chi2;
  fit.p_value = gsl_cdf_chisq_Q(sol.chi2, fit.dof);
  fit.outer_iterations = sol.outer;
  fit.inner_iterations = sol.inner;
  fit.sigma_eff = sol.sigma;
  const Raw& p = sol.p;
  fit.inv_zeta = p.c;
  fit.inv_zeta_err = std::sqrt(sol.cov[2][2]);
  fit.cov_inv_zeta = sol.cov;
  fit.p = {p.A, p.kappa, boundary ? std::numeric_limits<double>::infinity() : 1.0 / p.c};
  // (A, kappa, zeta) covariance by the delta method, d zeta / d c = -1/c^2;
  // on the boundary c is fixed and its row and column stay zero.
  const double jac[3] = {1.0, 1.0, boundary ? 0.0 : -1.0 / (p.c * p.c)};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) fit.cov[i][j] = jac[i] * sol.cov[i][j] * jac[j];
  for (int i = 0; i < 3; ++i) fit.err[i] = std::sqrt(fit.cov[i][i]);
  if (!boundary) {
    fit.s_star = stz_yield_ratio(fit.p);
    fit.s_star_err = std::sqrt(propagate(fit.cov, stz_yield_ratio_grad(fit.p)));
    fit.theta_star = std::atan(fit.s_star);
    fit.theta_star_err = fit.s_star_err / (1 + fit.s_star * fit.s_star);
  }
  // First bracket: the linear (1.645 sigma) estimate of the limit above the fit's c.
  fit.sigma_eff_free = free.sigma;
  const Solution limit = upper_limit(d, free.sigma, p.c, 1.645 * fit.inv_zeta_free_err);
  fit.inv_zeta_upper95 = limit.p.c;
  fit.zeta_lower95 = 1.0 / limit.p.c;
  fit.s_star_upper95 = stz_yield_ratio({limit.p.A, limit.p.kappa, fit.zeta_lower95});
  fit.theta_star_upper95 = std::atan(fit.s_star_upper95);
  return fit;
}

}  // namespace cdrheo::theory
