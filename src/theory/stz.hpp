#pragma once
// Steady-state STZ theory for granular flow (paper Section V, DESIGN.md 6).
// On the flowing branch (Lambda = 1, Delta = p / (zeta sigma)), with
// s = sigma/p and y = gd/sqrt(T):
//   y = f(s) = A [ sinh(kappa s) - cosh(kappa s) / (zeta s) ].
// Flow requires zeta s tanh(kappa s) > 1; the limit s* solves
// zeta s* tanh(kappa s*) = 1 (there f(s*) = 0), and the repose angle is
// theta* = atan(s*). f is increasing for s > s*, so the branch has a unique
// inverse s(y) for y >= 0. A, kappa, zeta must be positive and finite.
#include <array>
#include <vector>

namespace cdrheo::theory {

struct StzParams {
  double A = 1, kappa = 1, zeta = 1;
};

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;

// f(s), its derivative in s, and its gradient in (A, kappa, zeta). s > 0.
double stz_rate(const StzParams& p, double s);
double stz_rate_ds(const StzParams& p, double s);
Vec3 stz_rate_grad(const StzParams& p, double s);

// The stability limit s* (zeta s* tanh(kappa s*) = 1), its gradient in
// (A, kappa, zeta) (A does not enter: first entry 0), and theta* = atan(s*)
// in radians.
double stz_yield_ratio(const StzParams& p);
Vec3 stz_yield_ratio_grad(const StzParams& p);
double stz_repose_angle(const StzParams& p);

// The inverse on the flowing branch: s >= s* with f(s) = rate, rate >= 0
// (bracketed Brent root). cdrheo::Error for a negative or non-finite rate.
double stz_stress_ratio(const StzParams& p, double rate);

// Distance of a measured point (s +- s_err, y +- y_err) from the curve in
// units of its effective error: (y - f(s)) / sqrt(y_err^2 + (f'(s) s_err)^2)
// (the measure the fit minimises, see fit_stz).
double stz_residual(const StzParams& p, double s, double s_err, double y, double y_err);

// Points (s_k +- s_err_k, y_k +- y_err_k): steady sigma/p and gd/sqrt(T) of
// the shear runs with their standard errors.
struct StzData {
  std::vector<double> s, s_err, y, y_err;
};

struct StzFit {
  StzParams p;
  Vec3 err{};             // standard errors from cov
  Mat3 cov{};             // of (A, kappa, zeta), from cov_inv_zeta by the delta method
  // The fit itself runs in (A, kappa, 1/zeta): zeta -> infinity (no yield
  // stress) is then reachable. Covariance (J^T W J)^-1 with the effective
  // variances, not rescaled by chi2/dof.
  double inv_zeta = 0, inv_zeta_err = 0;
  Mat3 cov_inv_zeta{};
  double chi2 = 0;        // sum (y - f(s))^2 / sigma_eff^2 at the solution
  int dof = 0;            // points - 3
  int outer_iterations = 0;  // effective-variance updates until the parameters stopped moving
  int inner_iterations = 0;  // trust-region steps of the last inner fit
  std::vector<double> sigma_eff;  // per point: sqrt(y_err^2 + (f'(s) s_err)^2)
  double s_star = 0, s_star_err = 0;          // stability limit and its error (delta method)
  double theta_star = 0, theta_star_err = 0;  // repose angle [rad] and its error
};

// Weighted nonlinear least squares of y = f(s) (GSL gsl_multifit_nlinear,
// Levenberg-Marquardt trust region, analytic Jacobian).
//
// Both coordinates carry errors. To first order, a point whose true stress
// ratio is s_k + ds has y_k - f(s_k) = dy - f'(s_k) ds, of variance
// y_err^2 + (f'(s_k) s_err)^2 when dy and ds are independent: the effective
// variance (Orear 1982), the first-order form of the maximum-likelihood
// (orthogonal-distance) fit. It depends on the parameters through f', so it
// is recomputed at the current solution and the fit repeated until the
// parameters change by less than 1e-9 (relative); the covariance is that of
// the last fit. Not included: the correlation of the s and y noise (both
// come from the same time series) - the errors are treated as independent.
//
// Parameters: (A, kappa, c = 1/zeta), so that c -> 0 (zeta -> infinity, no
// yield stress) is an ordinary point; c is left free in sign. Start: for
// kappa on a log grid the model is linear in (A, A c); the best weighted
// linear solution with A > 0 starts the fit. Settled when no parameter moves
// by more than 1e-6 of its standard error between effective-variance updates.
// cdrheo::Error for fewer than 4 points, non-positive or non-finite data or
// errors, a fit that does not converge, a singular covariance, or a best
// 1/zeta <= 0 (no yield stress: the STZ branch with zeta > 0 does not
// describe the points; the message gives 1/zeta and its error).
StzFit fit_stz(const StzData& d);

// The variance of a function of the parameters with gradient g: g^T cov g.
double propagate(const Mat3& cov, const Vec3& g);

}  // namespace cdrheo::theory
