#pragma once
// Steady-state STZ theory for granular flow (paper Section V; docs/conventions.md).
// On the flowing branch (Lambda = 1, Delta = p / (zeta sigma)), with
// s = sigma/p and y = gd/sqrt(T):
//   y = f(s) = A [ sinh(kappa s) - cosh(kappa s) / (zeta s) ].
// Flow requires zeta s tanh(kappa s) > 1; the limit s* solves
// zeta s* tanh(kappa s*) = 1 (there f(s*) = 0), and the repose angle is
// theta* = atan(s*). f is increasing for s > s*, so the branch has a unique
// inverse s(y) for y >= 0. A and kappa must be positive and finite, zeta
// positive and may be +infinity: no yield stress (c = 1/zeta = 0), where
// f(s) = A sinh(kappa s), s* = 0 (every s > 0 flows) and theta* = 0.
#include <array>
#include <string>
#include <vector>

#include "base/error.hpp"

namespace cdrheo::theory {

// The least-squares fit found no minimum (a sweep the STZ relation cannot
// describe, or too few points): a result to report, not a broken run.
// no_convergence: the free fit's iteration did not converge, which on the
// paper study's mu = 0.4 sweep is its walk towards the family's edge
// kappa -> 0 (theory/stz_linear_limit.hpp); figure 17 then tests that edge.
class StzFitFailed : public Error {
 public:
  explicit StzFitFailed(const std::string& what, bool no_convergence = false)
      : Error(what), no_convergence_(no_convergence) {}
  bool no_convergence() const { return no_convergence_; }

 private:
  bool no_convergence_;
};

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
// in radians. zeta = infinity: s* = 0, gradient 0 (in zeta; in c = 1/zeta
// it diverges, s* ~ sqrt(c / kappa), so the delta method fails there and
// fit_stz gives an upper limit instead).
double stz_yield_ratio(const StzParams& p);
Vec3 stz_yield_ratio_grad(const StzParams& p);
double stz_repose_angle(const StzParams& p);

// The inverse on the flowing branch: s >= s* with f(s) = rate, rate >= 0
// (bracketed Brent root; zeta = infinity: asinh(rate / A) / kappa).
// cdrheo::Error for a negative or non-finite rate.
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

// Where the fit lies in the physical region c = 1/zeta >= 0.
enum class StzFitRegion {
  interior,  // best c > 0: the three-parameter fit, zeta = 1/c finite
  boundary,  // unconstrained best c <= 0: the fit at c = 0 (zeta = infinity, no yield stress)
};

// The two pivot stress ratios s_1 < s_2 of the fit's parameters
// (u1, u2, kappa), u_i = ln f(s_i); see theory/stz_parametrisation.hpp.
struct StzPivots {
  double s1 = 0, s2 = 0;
};

// One end of a profile-likelihood interval.
enum class StzIntervalEnd {
  crossing,  // the profile chi2 crosses its minimum + delta there
  boundary,  // it stays below up to the physical boundary c = 0: c and s* end at 0 (theta* 0, zeta +infinity)
  open,      // no crossing within the search range (stz_profile.hpp): the end is 0 or +infinity
};

struct StzInterval {
  double lo = 0, hi = 0;
  StzIntervalEnd lo_end = StzIntervalEnd::crossing, hi_end = StzIntervalEnd::crossing;
};

// Profile-likelihood intervals at one chi2 rise delta (1: 68.3%, 3.841:
// 95%, for one parameter): where the chi2 minimised over the other
// parameters (c >= 0) stays within delta of its minimum. theta* in radians.
struct StzProfileIntervals {
  double delta_chi2 = 0;
  StzInterval A, kappa, inv_zeta, zeta, theta_star;
};

struct StzFit {
  StzFitRegion region = StzFitRegion::interior;
  bool at_boundary() const { return region == StzFitRegion::boundary; }
  StzParams p;            // boundary: zeta = +infinity
  Vec3 err{};             // standard errors from cov
  Mat3 cov{};             // of (A, kappa, zeta), from cov_inv_zeta by the delta method
  // The covariance of (A, kappa, 1/zeta), from that of the fit's own
  // parameters (below) by the delta method: zeta -> infinity (no yield
  // stress) is reachable. Covariances are (J^T W J)^-1 with the effective
  // variances, not rescaled by chi2/dof. Boundary: the covariance of the
  // two-parameter fit at c = 0; c is fixed there, so its row and column (and
  // zeta's in cov) are zero, and inv_zeta = inv_zeta_err = 0.
  double inv_zeta = 0, inv_zeta_err = 0;
  Mat3 cov_inv_zeta{};
  // The parameters the fit moves (theory/stz_parametrisation.hpp): the log
  // rates u_i = ln f(s_i) at the two pivots and kappa, nearly uncorrelated
  // where (A, kappa, 1/zeta) are not. Inside: the fit's three parameters.
  // Boundary: (u1, u2) are the free ones and kappa follows from them (c = 0),
  // so kappa's row of pivot_cov is that of a function of u1, u2
  // (pivot_free_parameters = 2).
  StzPivots pivots;
  Vec3 pivot_params{}, pivot_err{};
  Mat3 pivot_cov{}, pivot_corr{};
  int pivot_free_parameters = 3;
  // The unconstrained three-parameter fit's c and its error (c may be <= 0:
  // that is what puts the fit on the boundary); equal to inv_zeta(_err) inside.
  double inv_zeta_free = 0, inv_zeta_free_err = 0;
  // One-sided 95% upper limit on c from the profile chi2 (see fit_stz), the
  // matching lower limit on zeta (1 / it) and upper limits on s* and theta*.
  double inv_zeta_upper95 = 0, zeta_lower95 = 0, s_star_upper95 = 0, theta_star_upper95 = 0;
  // Profile-likelihood intervals (see fit_stz): 68.3% (delta chi2 = 1) and
  // 95% (3.841), on the chi2 surface of the upper limit, whose minimum over
  // c >= 0 is profile_chi2_min.
  double profile_chi2_min = 0;
  StzProfileIntervals interval68, interval95;
  // The surface's minimum at c = 0, the member with no yield stress
  // (y = A sinh(kappa s)); profile_chi2_min on the boundary. Not the c -> 0+
  // limit: along kappa -> 0, A -> infinity the profile of c stays low with
  // a finite yield (theory/stz_linear_limit.hpp), so an interval of c open
  // at 0 does not allow s* = 0; this does, within 3.841 of the minimum.
  double chi2_no_yield = 0;
  double chi2 = 0;        // sum (y - f(s))^2 / sigma_eff^2 at the solution
  int dof = 0;            // points - 3 (boundary: points - 2)
  double p_value = 0;     // P(chi2_dof >= chi2): the chance of a worse fit if the model and the errors are right
  int outer_iterations = 0;  // effective-variance updates until the parameters stopped moving
  int inner_iterations = 0;  // trust-region steps of the last inner fit
  std::vector<double> sigma_eff;  // per point: sqrt(y_err^2 + (f'(s) s_err)^2)
  std::vector<double> sigma_eff_free;  // the same for the free fit: the weights of the upper limit and the intervals
  // Stability limit and repose angle [rad] with errors (delta method).
  // Boundary: s* = theta* = 0 with error 0 (see the upper limits above).
  double s_star = 0, s_star_err = 0;
  double theta_star = 0, theta_star_err = 0;
};

// The fit with c = 1/zeta held at a value >= 0, A and kappa free. Without
// sigma: the effective variances iterated as in fit_stz (at c = 0 the
// boundary fit). With sigma: those per-point errors held fixed, the global
// minimum over kappa (theory/stz_profile.hpp); with the free fit's
// sigma_eff_free, the chi2 surface of fit_stz's upper limit and intervals.
struct StzProfilePoint {
  double A = 0, kappa = 0, inv_zeta = 0, chi2 = 0;
};
StzProfilePoint profile_stz(const StzData& d, double inv_zeta);
StzProfilePoint profile_stz(const StzData& d, double inv_zeta, const std::vector<double>& sigma);

// Weighted nonlinear least squares of y = f(s) (GSL gsl_multifit_nlinear,
// Levenberg-Marquardt trust region, analytic Jacobian).
//
// Both coordinates carry errors. To first order, a point whose true stress
// ratio is s_k + ds has y_k - f(s_k) = dy - f'(s_k) ds, of variance
// y_err^2 + (f'(s_k) s_err)^2 when dy and ds are independent: the effective
// variance (Orear 1982), the first-order form of the maximum-likelihood
// (orthogonal-distance) fit. It depends on the parameters through f', so it
// is recomputed at the current solution and the fit repeated until no
// parameter moves by more than 1e-6 of its standard error; the covariance is
// that of the last fit. Not included: the correlation of the s and y noise
// (both come from the same time series) - the errors are treated as
// independent.
//
// Parameters: the log rates at two pivot stress ratios and kappa, (u1, u2,
// kappa) (theory/stz_parametrisation.hpp: nearly uncorrelated, where A and
// kappa are -0.98 to -0.9999 correlated); c = 1/zeta follows and is free in
// sign, so c -> 0 (zeta -> infinity, no yield stress) is an ordinary point.
// Start: for kappa on a log grid the model is linear in (A, A c); the best
// weighted linear solution with A > 0 (and the yield below the first pivot)
// starts the fit.
//
// The physical region is c >= 0. If the free best c is <= 0, the maximum-
// likelihood fit constrained to c >= 0 lies on the boundary c = 0 (to the
// extent chi2 is near quadratic in c, with its minimum outside the region):
// the fit is then the two-parameter one, y = A sinh(kappa s), in (u1, kappa)
// with the effective variances iterated as above, region = boundary,
// zeta = infinity, dof = points - 2.
//
// Limits and intervals live on the chi2 surface with the weights held at the
// free fit's effective errors (sigma_eff_free; the effective-variance fixed
// point itself minimises no function), whose minimum over c >= 0,
// profile_chi2_min, is the fit inside the region and the surface's value at
// c = 0 on the boundary. The one-sided 95% upper limit on c is where the
// profile chi2(c) exceeds that minimum by 2.7055 (= 1.645^2); s* and theta*
// at that c (with the profile's A, kappa there) are their upper limits.
// The profile-likelihood intervals (interval68, interval95) of A, kappa, c,
// zeta and theta* are where each one's profile (theory/stz_profile.hpp)
// stays within 1 and 3.841 of it: not symmetric, and open-ended where the
// data allow it (zeta up to infinity and theta* down to 0 where c = 0 is
// inside; no crossing within the search range: end `open`). Coverage: for a
// true c away from 0 the usual one; near c = 0 conservative, as the
// reference S(0) lies above the free minimum.
// cdrheo::Error for fewer than 4 points, points at fewer than two distinct
// sigma/p, non-positive or non-finite data or errors, a fit that does not
// converge, a singular covariance, or a profile below the reference (a
// second minimum: StzFitFailed), or no upper limit on c below 10.
StzFit fit_stz(const StzData& d);

// The variance of a function of the parameters with gradient g: g^T cov g.
double propagate(const Mat3& cov, const Vec3& g);

// J C J^T: the covariance of functions with Jacobian J of parameters with covariance C.
Mat3 transform_covariance(const Mat3& J, const Mat3& C);

// C_ij / sqrt(C_ii C_jj); NaN where a variance is 0 (a fixed parameter).
Mat3 correlation_matrix(const Mat3& C);

}  // namespace cdrheo::theory
