#include "app/alpha_fit.hpp"

#include "app/sweep_output.hpp"

namespace cdrheo::app {

theory::ExponentialFit fit_alpha_vs_nu(const SweepOutcome& sweep, double max_nu) {
  std::vector<double> nu, a, e;
  for (std::size_t k : trusted_points(sweep)) {
    const ShearPointResult& r = sweep.results[k];
    if (r.point.nu > max_nu) continue;
    nu.push_back(r.point.nu);
    a.push_back(r.steady.at("alpha").mean);
    e.push_back(r.steady.at("alpha").error);
  }
  return theory::fit_exponential(nu, a, e);
}

}  // namespace cdrheo::app
