#include "theory/energy_balance.hpp"

#include <cmath>

#include "base/error.hpp"

namespace cdrheo::theory {

double steady_T_over_p(double mean_radius, double sigma_over_p, double gd_over_sqrtT, double alpha) {
  for (double v : {mean_radius, sigma_over_p, gd_over_sqrtT, alpha})
    if (!(v > 0) || !std::isfinite(v))
      throw Error("steady energy balance needs positive finite <R>, sigma/p, gd/sqrt(T) and alpha");
  return mean_radius * sigma_over_p * gd_over_sqrtT / alpha;
}

}  // namespace cdrheo::theory
