#pragma once
// The steady energy balance of the theory (paper eq. tempeqn with dT/dt = 0):
// sigma gd = alpha T^(3/2) / <R>. Divided by p T: alpha T / (p <R>) =
// (sigma/p) (gd/sqrt T), so
//   T/p = <R> (sigma/p) (gd/sqrt T) / alpha.
// With alpha(nu) from figure 13's fit and gd/sqrt T either measured or from
// the STZ relation f(sigma/p), this predicts T/p at a state point.
namespace cdrheo::theory {

// cdrheo::Error unless every argument is positive and finite.
double steady_T_over_p(double mean_radius, double sigma_over_p, double gd_over_sqrtT, double alpha);

}  // namespace cdrheo::theory
