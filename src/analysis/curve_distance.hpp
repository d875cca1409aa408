#pragma once
// How far a point (nu, value) sits from a curve known at a few nu with
// errors (the shear sweep), in combined error bars: the curve is
// interpolated linearly at the point's nu and the distance divided by the
// quadrature sum of the point's error, the interpolated curve's error and
// the slope times the point's error in nu. Used by figure 9 (incline points
// against the shear curve).
#include <string>
#include <vector>

#include "store/shear_sweep.hpp"

namespace cdrheo::app {

struct Curve {
  std::vector<double> nu, value, error;  // increasing nu
};

// The trusted points of a shear sweep for one steady quantity, sorted by nu.
Curve shear_curve(const SweepOutcome& o, const std::string& quantity);

struct CurveDistance {
  double curve = 0, curve_err = 0;  // curve at the point's nu (interpolated or extrapolated)
  double slope = 0;                 // d curve / d nu there
  double combined_err = 0;          // sqrt(err^2 + curve_err^2 + (slope nu_err)^2)
  double z = 0;                     // (value - curve) / combined_err
  bool extrapolated = false;        // nu outside the curve's range, within max_extrapolation
  bool outside = false;             // farther out than that: curve, z are NaN
};

// Throws cdrheo::Error if the curve has fewer than two points.
CurveDistance distance_to_curve(const Curve& c, double nu, double nu_err, double value, double value_err,
                                double max_extrapolation);

}  // namespace cdrheo::app
