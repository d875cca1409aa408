#pragma once
// The STZ curve in the parameters the fit works in, (A, kappa, c = 1/zeta):
// f(s) = A g(s), g(s) = sinh(kappa s) - c cosh(kappa s) / s. c = 0 (zeta =
// infinity, no yield stress) is an ordinary point there, which the data may
// approach (zeta itself would run off). Shared by the fit (stz.cpp), its
// parametrisation (stz_parametrisation.cpp) and its profiles (stz_profile.cpp).
#include <cmath>

#include "theory/stz.hpp"

namespace cdrheo::theory {

// sinh and cosh overflow near 710; the branch is refused well before.
inline constexpr double kMaxArgument = 600.0;

struct StzRaw {
  double A, kappa, c;
};

inline double stz_shape(double kappa, double c, double s) { return std::sinh(kappa * s) - c * std::cosh(kappa * s) / s; }

inline double raw_rate(const StzRaw& p, double s) { return p.A * stz_shape(p.kappa, p.c, s); }

inline double raw_rate_ds(const StzRaw& p, double s) {
  const double ks = p.kappa * s, sh = std::sinh(ks), ch = std::cosh(ks);
  return p.A * (p.kappa * ch - p.c * p.kappa * sh / s + p.c * ch / (s * s));
}

// Gradient of f in (A, kappa, c).
inline Vec3 raw_grad(const StzRaw& p, double s) {
  const double ks = p.kappa * s, sh = std::sinh(ks), ch = std::cosh(ks);
  return {sh - p.c * ch / s, p.A * (s * ch - p.c * sh), -p.A * ch / s};
}

}  // namespace cdrheo::theory
