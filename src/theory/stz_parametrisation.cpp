#include "theory/stz_parametrisation.hpp"

#include <cmath>
#include <string>

#include "base/error.hpp"

namespace cdrheo::theory {

namespace {

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

// d ln g / d kappa and d ln g / d c at s.
struct LogShapeGrad {
  double kappa, c;
};
LogShapeGrad log_shape_grad(const StzRaw& p, double s) {
  const double ks = p.kappa * s, sh = std::sinh(ks), ch = std::cosh(ks), g = sh - p.c * ch / s;
  return {(s * ch - p.c * sh) / g, -ch / (s * g)};
}

}  // namespace

StzPivots stz_pivots(const std::vector<double>& s, const std::vector<double>& weight) {
  if (s.size() != weight.size() || s.empty()) throw Error("STZ pivots: one weight per point needed");
  double w0 = 0, w1 = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (!finite_positive(weight[k]) || !std::isfinite(s[k])) throw Error("STZ pivots: weights must be positive and finite");
    w0 += weight[k], w1 += weight[k] * s[k];
  }
  const double mean = w1 / w0;
  double p11 = 0, sp11 = 0;  // <P1, P1> and <s P1, P1>, P1 = s - mean
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double d = s[k] - mean;
    p11 += weight[k] * d * d, sp11 += weight[k] * s[k] * d * d;
  }
  // P2 = (s - alpha)(s - mean) - variance, alpha = <s P1, P1> / <P1, P1>: its roots.
  const double variance = p11 / w0;
  if (!(variance > 1e-24 * (1 + mean * mean)))
    throw Error("STZ fit needs points at two or more distinct sigma/p");
  const double alpha = sp11 / p11;
  const double half_gap = 0.5 * std::sqrt((alpha - mean) * (alpha - mean) + 4 * variance);
  const double centre = 0.5 * (alpha + mean);
  return {centre - half_gap, centre + half_gap};
}

bool pivot_params(const StzRaw& p, const StzPivots& pivots, Vec3& q) {
  const double g1 = stz_shape(p.kappa, p.c, pivots.s1), g2 = stz_shape(p.kappa, p.c, pivots.s2);
  if (!finite_positive(p.A) || !finite_positive(p.kappa) || !finite_positive(g1) || !finite_positive(g2)) return false;
  q = {std::log(p.A * g1), std::log(p.A * g2), p.kappa};
  return std::isfinite(q[0]) && std::isfinite(q[1]);
}

Mat3 pivot_params_grad(const StzRaw& p, const StzPivots& pivots) {
  const LogShapeGrad g1 = log_shape_grad(p, pivots.s1), g2 = log_shape_grad(p, pivots.s2);
  return {{{1 / p.A, g1.kappa, g1.c}, {1 / p.A, g2.kappa, g2.c}, {0.0, 1.0, 0.0}}};
}

bool StzParametrisation::to_raw(const Vec3& q, StzRaw& p) const {
  const double kappa = c_free ? q[2] : q[1];
  if (!finite_positive(kappa) || !std::isfinite(q[0])) return false;
  const double s1 = pivots.s1, s2 = pivots.s2;
  double c = c_held;
  if (c_free) {
    if (!std::isfinite(q[1])) return false;
    // g(s2) = r g(s1) is linear in c; its denominator is negative exactly where g(s1) > 0.
    const double r = std::exp(q[1] - q[0]);
    const double den = std::cosh(kappa * s2) / s2 - r * std::cosh(kappa * s1) / s1;
    if (!(den < 0)) return false;
    c = (std::sinh(kappa * s2) - r * std::sinh(kappa * s1)) / den;
  }
  // The level at s1 with c free, at s2 with c held (there the yield may lie above s1).
  const double g = stz_shape(kappa, c, c_free ? s1 : s2);
  p = {std::exp(q[0]) / g, kappa, c};
  return finite_positive(g) && finite_positive(p.A) && std::isfinite(c);
}

bool StzParametrisation::from_raw(const StzRaw& p, Vec3& q) const {
  if (!finite_positive(p.A) || !finite_positive(p.kappa)) return false;
  if (!c_free) {
    const double g2 = stz_shape(p.kappa, p.c, pivots.s2);
    q = {std::log(p.A * g2), p.kappa, 0.0};
    return p.c == c_held && finite_positive(g2) && std::isfinite(q[0]);
  }
  return pivot_params(p, pivots, q);
}

Mat3 StzParametrisation::raw_jacobian(const StzRaw& p) const {
  const LogShapeGrad g1 = log_shape_grad(p, pivots.s1), g2 = log_shape_grad(p, pivots.s2);
  if (!c_free) return {{{p.A, -p.A * g2.kappa, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 0.0}}};
  // Inverse of pivot_params_grad: du_i = dA/A + L_i dkappa + C_i dc.
  const double dC = g2.c - g1.c, dL = g2.kappa - g1.kappa;
  return {{{p.A * g2.c / dC, -p.A * g1.c / dC, p.A * (-g1.kappa + g1.c * dL / dC)},
           {0.0, 0.0, 1.0},
           {-1 / dC, 1 / dC, -dL / dC}}};
}

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) m[i][j] += a[i][k] * b[k][j];
  return m;
}

}  // namespace cdrheo::theory
