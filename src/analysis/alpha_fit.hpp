#pragma once
// alpha(nu) of one density sweep fitted as a exp(b nu) (figure 13), shared by
// figure 13 (which draws it) and figure 14 (whose energy-balance closure uses it).
#include <string>

#include "store/shear_sweep.hpp"
#include "io/h5file.hpp"
#include "theory/exponential_fit.hpp"

namespace cdrheo::app {

// The paper's simple-shear data stop near nu = 0.8; our mu = 0 sweep goes to
// 0.83, where alpha grows faster than the exponential (chi2 says so).
inline constexpr double kAlphaFitMaxNu = 0.805;

// Weighted fit over the trusted points with nu <= max_nu (steady alpha and its
// block-averaging error). cdrheo::Error if fewer than 3 points qualify.
theory::ExponentialFit fit_alpha_vs_nu(const SweepOutcome& sweep, double max_nu);

// The fit as attributes of `group` (model, a, a_err, b, b_err, chi2, dof,
// max_nu): one layout for figures 13 and 14 (docs/hdf5_layout.md, alpha_fit).
void write_alpha_fit(io::H5Writer& h5, const std::string& group, const theory::ExponentialFit& f, double max_nu);

}  // namespace cdrheo::app
