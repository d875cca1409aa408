#include "analysis/curve_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "store/shear_sweep.hpp"
#include "base/error.hpp"

namespace cdrheo::app {

Curve shear_curve(const SweepOutcome& o, const std::string& quantity) {
  std::vector<std::size_t> k = trusted_points(o);
  std::sort(k.begin(), k.end(), [&](std::size_t a, std::size_t b) { return o.results[a].point.nu < o.results[b].point.nu; });
  Curve c;
  for (std::size_t i : k) {
    c.nu.push_back(o.results[i].point.nu);
    c.value.push_back(o.results[i].steady.at(quantity).mean);
    c.error.push_back(o.results[i].steady.at(quantity).error);
  }
  return c;
}

CurveDistance distance_to_curve(const Curve& c, double nu, double nu_err, double value, double value_err,
                                double max_extrapolation) {
  const std::size_t n = c.nu.size();
  if (n < 2 || c.value.size() != n || c.error.size() != n)
    throw Error("a curve to compare with needs at least two points with values and errors");
  CurveDistance d;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (nu < c.nu.front() - max_extrapolation || nu > c.nu.back() + max_extrapolation || !std::isfinite(nu)) {
    d.outside = true;
    d.curve = d.curve_err = d.slope = d.combined_err = d.z = nan;
    return d;
  }
  d.extrapolated = nu < c.nu.front() || nu > c.nu.back();
  // Segment [a, a+1] holding nu (the end segments extrapolate).
  std::size_t a = static_cast<std::size_t>(std::upper_bound(c.nu.begin(), c.nu.end(), nu) - c.nu.begin());
  a = std::clamp<std::size_t>(a, 1, n - 1) - 1;
  const double w = (nu - c.nu[a]) / (c.nu[a + 1] - c.nu[a]);
  d.curve = (1 - w) * c.value[a] + w * c.value[a + 1];
  // Independent points: the variance of the weighted sum.
  d.curve_err = std::sqrt((1 - w) * (1 - w) * c.error[a] * c.error[a] + w * w * c.error[a + 1] * c.error[a + 1]);
  d.slope = (c.value[a + 1] - c.value[a]) / (c.nu[a + 1] - c.nu[a]);
  d.combined_err = std::sqrt(value_err * value_err + d.curve_err * d.curve_err + d.slope * d.slope * nu_err * nu_err);
  d.z = (value - d.curve) / d.combined_err;
  return d;
}

}  // namespace cdrheo::app
