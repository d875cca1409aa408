// fit_stz and profile_stz (declared in theory/stz.hpp): the effective-variance
// least-squares fit of the STZ relation, its limits and intervals.
#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "base/error.hpp"
#include "theory/solve1d.hpp"
#include "theory/stz.hpp"
#include "theory/stz_curve.hpp"
#include "theory/stz_linear_limit.hpp"
#include "theory/stz_parametrisation.hpp"
#include "theory/stz_profile.hpp"

namespace cdrheo::theory {

namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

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

// Fixed by the data alone (weights 1/y_err^2), so the parameters keep their
// meaning while the effective variances are iterated.
StzPivots data_pivots(const StzData& d) {
  std::vector<double> w;
  for (double e : d.y_err) w.push_back(1.0 / (e * e));
  return stz_pivots(d.s, w);
}

// Start: the minimum over kappa of the chi2 with the data's own errors, the
// model linear in (A, A c) at each kappa; c >= 0 (c held: that c). The free
// start keeps kappa s_max in [0.01, 50], nearly linear to strongly
// exponential branches: towards kappa = 0 the model tends to A kappa s -
// A c / s, a flat direction the trust region cannot leave. If its yield lies
// above the first pivot, the start at c = 0.
StzRaw start_of(const StzData& d, const StzParametrisation& par, Vec3& q) {
  const StzHeldChi2 S(d, d.y_err);
  StzProfilePoint p0 = par.c_free ? S.minimum(0.01, 50.0) : S.at(StzProfiled::inv_zeta, par.c_held);
  StzRaw p{p0.A, p0.kappa, p0.inv_zeta};
  if (par.c_free && !par.from_raw(p, q)) {
    p0 = S.at(StzProfiled::inv_zeta, 0.0);
    p = {p0.A, p0.kappa, 0.0};
  }
  if (!par.from_raw(p, q))
    throw StzFitFailed("STZ fit: no starting point with A > 0 and the yield below the pivots (points that do not rise "
                       "with sigma/p, or 1/zeta held too large)");
  return p;
}

struct FitContext {
  const StzData* d;
  const std::vector<double>* sigma;
  const StzParametrisation* par;
};

Vec3 vec_of(const gsl_vector* x) {
  Vec3 q{};
  for (std::size_t j = 0; j < x->size; ++j) q[j] = gsl_vector_get(x, j);
  return q;
}

// A and kappa positive, c finite (its sign is the data's verdict on a yield stress).
bool usable(const StzRaw& p, const StzData& d) {
  if (!positive_finite(p.A) || !positive_finite(p.kappa) || !std::isfinite(p.c)) return false;
  for (double s : d.s)
    if (p.kappa * s > kMaxArgument) return false;
  return true;
}

bool raw_at(const gsl_vector* x, const FitContext& c, StzRaw& p) {
  return c.par->to_raw(vec_of(x), p) && usable(p, *c.d);
}

int residuals(const gsl_vector* x, void* ctx, gsl_vector* f) {
  const auto& c = *static_cast<FitContext*>(ctx);
  StzRaw p{};
  if (!raw_at(x, c, p)) return GSL_EDOM;  // the trust region retries a smaller step
  for (std::size_t k = 0; k < c.d->s.size(); ++k)
    gsl_vector_set(f, k, (raw_rate(p, c.d->s[k]) - c.d->y[k]) / (*c.sigma)[k]);
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* x, void* ctx, gsl_matrix* J) {
  const auto& c = *static_cast<FitContext*>(ctx);
  StzRaw p{};
  if (!raw_at(x, c, p)) return GSL_EDOM;
  const Mat3 T = c.par->raw_jacobian(p);  // d(A, kappa, c) / dq
  for (std::size_t k = 0; k < c.d->s.size(); ++k) {
    const Vec3 g = raw_grad(p, c.d->s[k]);
    for (int j = 0; j < c.par->size(); ++j)
      gsl_matrix_set(J, k, j, (g[0] * T[0][j] + g[1] * T[1][j] + g[2] * T[2][j]) / (*c.sigma)[k]);
  }
  return GSL_SUCCESS;
}

// Iteration cap of one fit. In (A, kappa, c), where the branch is nearly
// straight over the data (paper preset, mu = 0.4: A = 3.4 +- 6.3, kappa =
// 0.34 +- 0.61), the minimum lay in a long curved A-kappa valley that the
// trust region walked in small steps (500 iterations were too few); the
// pivot parameters straighten it, and the cap stays as a guard. Each
// iteration costs microseconds.
constexpr std::size_t kMaxIter = 20000;

// GSL returns GSL_EMAXITER when no step lowers the cost any more, on the
// first iteration (the start, the previous effective-variance solution, is
// already the minimum) or later (at the minimum to round-off, where the step
// tests cannot pass). Accepted if the Gauss-Newton step from the position
// would lower chi2 by at most 1e-9 of it: the decrement g^T (J^T J)^-1 g,
// g = J^T r, is invariant to how the parameters are correlated.
bool at_minimum(gsl_multifit_nlinear_workspace* w, std::size_t np) {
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
  return std::abs(decrement) <= 1e-9 * std::max(cost, 1.0);
}

struct InnerResult {
  Vec3 q{};
  Mat3 cov{};  // of q (zero beyond the parametrisation's size)
  double chi2 = 0;
  int iterations = 0;
};

// One weighted fit with fixed per-point sigma, from q0.
InnerResult inner_fit(const StzData& d, const std::vector<double>& sigma, const Vec3& q0, const StzParametrisation& par) {
  const std::size_t n = d.s.size(), np = static_cast<std::size_t>(par.size());
  FitContext ctx{&d, &sigma, &par};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residuals;
  fdf.df = jacobian;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = np;
  fdf.params = &ctx;
  gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
  fp.scale = gsl_multifit_nlinear_scale_more;  // invariant to the parameters' scales
  gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, np);
  gsl_vector* x0 = gsl_vector_alloc(np);
  for (std::size_t j = 0; j < np; ++j) gsl_vector_set(x0, j, q0[j]);
  int status = gsl_multifit_nlinear_init(x0, &fdf, w);
  int info = 0;
  if (status == GSL_SUCCESS) status = gsl_multifit_nlinear_driver(kMaxIter, 1e-10, 1e-10, 1e-10, nullptr, nullptr, &info, w);
  if (status == GSL_EMAXITER && at_minimum(w, np)) status = GSL_SUCCESS;
  InnerResult out;
  gsl_matrix* C = gsl_matrix_alloc(np, np);
  if (status == GSL_SUCCESS) {
    out.q = vec_of(gsl_multifit_nlinear_position(w));
    out.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w));
    gsl_blas_ddot(gsl_multifit_nlinear_residual(w), gsl_multifit_nlinear_residual(w), &out.chi2);
    status = gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, C);
    for (std::size_t i = 0; i < np; ++i)
      for (std::size_t j = 0; j < np; ++j) out.cov[i][j] = gsl_matrix_get(C, i, j);
  }
  gsl_matrix_free(C);
  gsl_vector_free(x0);
  gsl_multifit_nlinear_free(w);
  if (status != GSL_SUCCESS)
    throw StzFitFailed(std::string("STZ fit did not converge (") + gsl_strerror(status) + ")", true);
  return out;
}

struct Solution {
  StzParametrisation par;
  StzRaw p{};
  Vec3 q{};
  Mat3 cov_q{};  // of the fit's own parameters q
  double chi2 = 0;
  std::vector<double> sigma;  // effective errors of the last inner fit
  int outer = 0, inner = 0;
  Mat3 cov_raw() const { return transform_covariance(par.raw_jacobian(p), cov_q); }
};

// Inner fits with the effective variances recomputed at the current solution
// until no parameter moves by more than 1e-6 of its standard error.
Solution effective_variance_fit(const StzData& d, const StzParametrisation& par) {
  Solution sol;
  sol.par = par;
  StzRaw p = start_of(d, par, sol.q);
  sol.sigma = d.y_err;
  bool converged = false;
  for (int outer = 1; outer <= 100 && !converged; ++outer) {
    for (std::size_t k = 0; k < d.s.size(); ++k) {
      const double slope = raw_rate_ds(p, d.s[k]) * d.s_err[k];
      sol.sigma[k] = std::sqrt(d.y_err[k] * d.y_err[k] + slope * slope);
    }
    const InnerResult r = inner_fit(d, sol.sigma, sol.q, par);
    if (!par.to_raw(r.q, p) || !usable(p, d)) throw Error("STZ fit left the physical region (A and kappa must be positive)");
    converged = outer > 1;
    for (int i = 0; i < par.size(); ++i)
      converged = converged && std::abs(r.q[i] - sol.q[i]) <= 1e-6 * std::sqrt(std::abs(r.cov[i][i]));
    sol.q = r.q, sol.cov_q = r.cov, sol.chi2 = r.chi2, sol.inner = r.iterations, sol.outer = outer;
  }
  if (!converged) throw Error("STZ fit: the effective variances did not settle in 100 iterations");
  for (int i = 0; i < par.size(); ++i)
    if (!(sol.cov_q[i][i] > 0) || !std::isfinite(sol.cov_q[i][i]))
      throw Error("STZ fit: singular covariance (parameters not determined by the data)");
  sol.p = p;
  return sol;
}

}  // namespace

namespace {

// 1.6448536^2: chi2 rise of a one-sided 95% limit on one parameter.
constexpr double kDeltaChi2Upper95 = 2.705543454095404;
// chi2 rises of the two-sided 68.27% and 95% intervals of one parameter (1^2, 1.959964^2).
constexpr double kDeltaChi2Interval68 = 1.0, kDeltaChi2Interval95 = 3.841458820694124;

void check_profile_args(const StzData& d, double inv_zeta) {
  check_data(d);
  if (!std::isfinite(inv_zeta) || inv_zeta < 0) throw Error("STZ profile needs a finite 1/zeta >= 0");
}

// The parameters and their covariances, in (A, kappa, zeta), (A, kappa, 1/zeta)
// and the fit's own (u1, u2, kappa), with s* and theta* inside the region.
void set_parameters(StzFit& fit, const Solution& sol) {
  const bool boundary = fit.at_boundary();
  const StzRaw& p = sol.p;
  const Mat3 cov = sol.cov_raw();
  fit.inv_zeta = p.c;
  fit.inv_zeta_err = std::sqrt(cov[2][2]);
  fit.cov_inv_zeta = cov;
  fit.p = {p.A, p.kappa, boundary ? std::numeric_limits<double>::infinity() : 1.0 / p.c};
  // d zeta / d c = -1/c^2; on the boundary c is fixed and its row and column stay zero.
  const double jac[3] = {1.0, 1.0, boundary ? 0.0 : -1.0 / (p.c * p.c)};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) fit.cov[i][j] = jac[i] * cov[i][j] * jac[j];
  for (int i = 0; i < 3; ++i) fit.err[i] = std::sqrt(fit.cov[i][i]);
  if (!boundary) {
    fit.s_star = stz_yield_ratio(fit.p);
    fit.s_star_err = std::sqrt(propagate(fit.cov, stz_yield_ratio_grad(fit.p)));
    fit.theta_star = std::atan(fit.s_star);
    fit.theta_star_err = fit.s_star_err / (1 + fit.s_star * fit.s_star);
  }
  fit.pivots = sol.par.pivots;
  fit.pivot_free_parameters = sol.par.size();
  if (!pivot_params(p, fit.pivots, fit.pivot_params)) throw Error("STZ fit: the fitted yield lies above the pivots");
  // d(u1, u2, kappa) / dq: the identity inside; on the boundary q = (u2, kappa).
  const Mat3 K = multiply(pivot_params_grad(p, fit.pivots), sol.par.raw_jacobian(p));
  fit.pivot_cov = transform_covariance(K, sol.cov_q);
  for (int i = 0; i < 3; ++i) fit.pivot_err[i] = std::sqrt(fit.pivot_cov[i][i]);
  fit.pivot_corr = correlation_matrix(fit.pivot_cov);
}

// A relative bracketing step from a delta-method error, within [1e-3, 1].
double relative_step(double err, double value) {
  const double r = err / value;
  return std::isfinite(r) ? std::clamp(r, 1e-3, 1.0) : 0.1;
}

// The upper limit on c and the intervals, on the chi2 surface of the free
// fit's effective errors, from its minimum over c >= 0.
void set_limits(StzFit& fit, const StzData& d, const Solution& free) {
  const StzHeldChi2 S(d, free.sigma);
  const double c_ref = fit.at_boundary() ? 0.0 : free.p.c;
  const StzProfilePoint best = S.at(StzProfiled::inv_zeta, c_ref);
  fit.profile_chi2_min = best.chi2;
  fit.chi2_no_yield = c_ref > 0 ? S.at(StzProfiled::inv_zeta, 0.0).chi2 : best.chi2;
  // First bracket: the linear (1.645 sigma) estimate of the limit above the reference.
  const double c_step = std::max(fit.inv_zeta_free_err, 1e-6);
  const StzInterval up = stz_profile_interval(S, best, StzProfiled::inv_zeta, 1.645 * c_step, {kDeltaChi2Upper95})[0];
  if (up.hi_end != StzIntervalEnd::crossing)
    throw Error("STZ fit: no 95% upper limit on 1/zeta (chi2 stays within 2.71 of its minimum up to 1/zeta = 10)");
  const StzProfilePoint limit = S.at(StzProfiled::inv_zeta, up.hi);
  fit.inv_zeta_upper95 = up.hi;
  fit.zeta_lower95 = 1.0 / up.hi;
  fit.s_star_upper95 = stz_yield_ratio({limit.A, limit.kappa, fit.zeta_lower95});
  fit.theta_star_upper95 = std::atan(fit.s_star_upper95);

  StzProfileSteps steps;
  steps.A = relative_step(fit.err[0], fit.p.A);
  steps.kappa = relative_step(fit.err[1], fit.p.kappa);
  steps.c = c_step;
  const double s_ref = c_ref > 0 ? stz_yield_ratio({best.A, best.kappa, 1.0 / c_ref}) : 0.0;
  steps.s_star = std::max(stz_yield_ratio({best.A, best.kappa, 1.0 / (c_ref + c_step)}) - s_ref, 1e-4);
  const auto iv = stz_profile_intervals(S, best, steps, {kDeltaChi2Interval68, kDeltaChi2Interval95});
  fit.interval68 = iv[0];
  fit.interval95 = iv[1];
}

}  // namespace

StzProfilePoint profile_stz(const StzData& d, double inv_zeta) {
  check_profile_args(d, inv_zeta);
  GslHandlerOff guard;
  const Solution sol = effective_variance_fit(d, {data_pivots(d), false, inv_zeta});
  return {sol.p.A, sol.p.kappa, inv_zeta, sol.chi2};
}

StzProfilePoint profile_stz(const StzData& d, double inv_zeta, const std::vector<double>& sigma) {
  check_profile_args(d, inv_zeta);
  return StzHeldChi2(d, sigma).at(StzProfiled::inv_zeta, inv_zeta);
}

namespace {

// The free fit; where it finds no minimum, the failure says what the
// family's edge kappa -> 0 gives (theory/stz_linear_limit.hpp): the paper
// study's mu = 0.4 sweep walks there.
Solution free_fit(const StzData& d, const StzPivots& pivots) {
  try {
    return effective_variance_fit(d, {pivots, true, 0.0});
  } catch (const StzFitFailed& e) {
    std::string edge;
    try {
      const StzLinearLimit L = fit_stz_linear_limit(d);
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "; at the family's edge kappa -> 0 (A -> infinity), y = a s - b / s fits with a = %.4g(%.2g), "
                    "b = %.4g(%.2g), chi2/dof = %.3g/%d (p = %.2g), yield s* = sqrt(b / a) = %.4g",
                    L.a, L.a_err, L.b, L.b_err, L.chi2, L.dof, L.p_value, L.s_star);
      edge = buf;
    } catch (const Error&) {
    }
    throw StzFitFailed(e.what() + edge, e.no_convergence());
  }
}

}  // namespace

StzFit fit_stz(const StzData& d) {
  check_data(d);
  GslHandlerOff guard;
  const StzPivots pivots = data_pivots(d);
  StzFit fit;
  const Solution free = free_fit(d, pivots);
  fit.inv_zeta_free = free.p.c;
  fit.inv_zeta_free_err = std::sqrt(free.cov_raw()[2][2]);
  // c <= 0 is outside the physical region: the constrained fit is at c = 0.
  const bool boundary = !(free.p.c > 0);
  const Solution sol = boundary ? effective_variance_fit(d, {pivots, false, 0.0}) : free;
  fit.region = boundary ? StzFitRegion::boundary : StzFitRegion::interior;
  fit.dof = static_cast<int>(d.s.size()) - (boundary ? 2 : 3);
  fit.chi2 = sol.chi2;
  fit.p_value = gsl_cdf_chisq_Q(sol.chi2, fit.dof);
  fit.outer_iterations = sol.outer;
  fit.inner_iterations = sol.inner;
  fit.sigma_eff = sol.sigma;
  fit.sigma_eff_free = free.sigma;
  set_parameters(fit, sol);
  set_limits(fit, d, free);
  return fit;
}

}  // namespace cdrheo::theory
