#include "theory/stz.hpp"

#include <cmath>
#include <functional>
#include <string>

#include "base/error.hpp"
#include "theory/solve1d.hpp"
#include "theory/stz_curve.hpp"

namespace cdrheo::theory {

namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

// zeta = +infinity is the model without yield stress (c = 0).
void check_params(const StzParams& p) {
  if (!positive_finite(p.A) || !positive_finite(p.kappa) || !(p.zeta > 0))
    throw Error("STZ parameters A, kappa must be positive and finite, zeta positive (infinity: no yield stress)");
}

bool no_yield_stress(const StzParams& p) { return std::isinf(p.zeta); }

StzRaw raw_of(const StzParams& p) { return {p.A, p.kappa, 1.0 / p.zeta}; }

void check_ratio(const StzParams& p, double s) {
  if (!positive_finite(s)) throw Error("STZ relation needs a positive finite stress ratio sigma/p");
  if (p.kappa * s > kMaxArgument) throw Error("STZ relation: kappa sigma/p beyond " + std::to_string(kMaxArgument));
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
  return raw_rate(raw_of(p), s);
}

double stz_rate_ds(const StzParams& p, double s) {
  check_params(p);
  check_ratio(p, s);
  return raw_rate_ds(raw_of(p), s);
}

Vec3 stz_rate_grad(const StzParams& p, double s) {
  check_params(p);
  check_ratio(p, s);
  Vec3 g = raw_grad(raw_of(p), s);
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

Mat3 transform_covariance(const Mat3& J, const Mat3& C) {
  Mat3 out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) out[i][j] += J[i][a] * C[a][b] * J[j][b];
  return out;
}

Mat3 correlation_matrix(const Mat3& C) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = C[i][i] > 0 && C[j][j] > 0 ? C[i][j] / std::sqrt(C[i][i] * C[j][j]) : std::nan("");
  return r;
}

}  // namespace cdrheo::theory
