#pragma once
// The edge kappa -> 0 of the STZ family (theory/stz.hpp) at fixed A kappa
// and A / zeta: f(s) = A [sinh(kappa s) - cosh(kappa s) / (zeta s)] tends to
//   y = a s - b / s,   a = A kappa > 0, b = A / zeta >= 0,
// a finite yield s* = sqrt(b / a) with kappa -> 0 and zeta -> infinity. A
// sweep whose chi2 keeps falling along that edge has no STZ minimum (the
// trust region walks towards A = infinity); this two-parameter fit, linear
// in (a, b), says what the family's best description then is.
#include "theory/stz.hpp"

namespace cdrheo::theory {

struct StzLinearLimit {
  double a = 0, a_err = 0, b = 0, b_err = 0;
  double chi2 = 0;  // with the effective variances y_err^2 + (f'(s) s_err)^2
  int dof = 0;      // points - 2 (points - 1 with b held at 0)
  double p_value = 0;  // P(chi2_dof >= chi2)
  double cov_ab = 0;   // covariance of a and b (0 with b held at 0)
  double s_star = 0;  // sqrt(b / a)
  double s_star_err = 0;  // from (a, b) and their covariance; 0 with b held at 0
};

// Weighted least squares with the effective variances iterated to a fixed
// point; b >= 0 (a negative best b is refitted at b = 0). cdrheo::Error
// for fewer than 3 points, a non-positive sigma/p or error, or a <= 0.
StzLinearLimit fit_stz_linear_limit(const StzData& d);

// The edge curve: its rate a s - b / s (s > 0), the inverse on its flowing
// branch s >= s* (the positive root of a s^2 - y s - b = 0; cdrheo::Error for
// a negative or non-finite rate), and a point's distance from it as in the
// fit, (y - f(s)) / sqrt(y_err^2 + (f'(s) s_err)^2), f' = a + b / s^2.
double stz_edge_rate(const StzLinearLimit& L, double s);
double stz_edge_stress_ratio(const StzLinearLimit& L, double rate);
double stz_edge_residual(const StzLinearLimit& L, double s, double s_err, double y, double y_err);

}  // namespace cdrheo::theory
