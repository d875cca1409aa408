#include "analysis/alpha_fit.hpp"

#include "store/shear_sweep.hpp"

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

void write_alpha_fit(io::H5Writer& h5, const std::string& group, const theory::ExponentialFit& f, double max_nu) {
  h5.attr(group, "model", "alpha = a exp(b nu), weighted least squares on ln alpha over trusted points with nu <= max_nu");
  h5.attr(group, "a", f.a);
  h5.attr(group, "a_err", f.a_err);
  h5.attr(group, "b", f.b);
  h5.attr(group, "b_err", f.b_err);
  h5.attr(group, "chi2", f.chi2);
  h5.attr(group, "dof", f.dof);
  h5.attr(group, "p_value", f.p_value);
  h5.attr(group, "max_nu", max_nu);
}

}  // namespace cdrheo::app
