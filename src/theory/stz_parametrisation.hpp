#pragma once
// The parameters the STZ fit moves, and their map to (A, kappa, c = 1/zeta).
//
// In (A, kappa, c) the fit's minimum is a long curved valley: over the data
// the branch is nearly straight, so A and kappa trade off (correlation
// -0.98 to -0.9999), and a single centred pivot (u = ln f(s_c), kappa, c)
// only moves the trade-off to kappa and c, which share the slope (+0.9998 on
// the paper preset's mu = 0.4 points). The fit therefore works in
//   q = (u1, u2, kappa),  u_i = ln f(s_i),
// the log rates at two pivot stress ratios s_1 < s_2 fixed by the data: the
// two-point Gauss nodes of the points' weights 1/y_err^2, i.e. the roots of
// their second orthogonal polynomial. A line's values at these nodes are
// uncorrelated in a weighted fit, and a change of the curve that keeps both
// values is, to leading order, proportional to (s - s_1)(s - s_2), which is
// orthogonal to level and slope: kappa (the curvature, c following) is then
// nearly uncorrelated with u1 and u2 (largest |correlation| 0.13-0.31 on the
// quick study's points, the paper preset's mu = 0.4 ones and synthetic data,
// against 0.98-0.9999 in (A, kappa, c); Stz.PivotParametersAreWeaklyCorrelated).
// The weights are the data's (not the effective variances), so the pivots
// stay fixed while the fit iterates. With r = exp(u2 - u1), c and A follow in closed form:
//   c = [sinh(kappa s2) - r sinh(kappa s1)] / [cosh(kappa s2)/s2 - r cosh(kappa s1)/s1],
//   A = exp(u1) / g(s1),  g(s) = sinh(kappa s) - c cosh(kappa s)/s.
// Domain: kappa > 0 and g(s1) > 0 (the yield s* below the first pivot, well
// inside the data, as a curve through rates y > 0 has it); then g(s2) > 0 too.
// With c held (the boundary fit at c = 0, profile_stz) the parameters are
// (u2, kappa), the level at the upper pivot: only the yield must lie below s2.
#include <vector>

#include "theory/stz.hpp"
#include "theory/stz_curve.hpp"

namespace cdrheo::theory {

// The pivots of points s_k with weights w_k > 0. cdrheo::Error if the
// points have fewer than two distinct s (the nodes would coincide).
StzPivots stz_pivots(const std::vector<double>& s, const std::vector<double>& weight);

// The pivot parameters (u1, u2, kappa) of a raw point; false outside the domain.
bool pivot_params(const StzRaw& p, const StzPivots& pivots, Vec3& q);
// Their gradient d(u1, u2, kappa) / d(A, kappa, c) at p (inside the domain).
Mat3 pivot_params_grad(const StzRaw& p, const StzPivots& pivots);

// One fit's parameters: q = (u1, u2, kappa) with c free, or q = (u2, kappa)
// with c held (the third entry of q unused).
struct StzParametrisation {
  StzPivots pivots;
  bool c_free = true;
  double c_held = 0;
  int size() const { return c_free ? 3 : 2; }
  // false outside the domain (kappa <= 0, g(s1) <= 0 (c held: g(s2) <= 0), non-finite values).
  bool to_raw(const Vec3& q, StzRaw& p) const;
  bool from_raw(const StzRaw& p, Vec3& q) const;
  // d(A, kappa, c) / dq at p (columns beyond size() zero).
  Mat3 raw_jacobian(const StzRaw& p) const;
};

Mat3 multiply(const Mat3& a, const Mat3& b);

}  // namespace cdrheo::theory
