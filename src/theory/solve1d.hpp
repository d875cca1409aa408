#pragma once
// One-dimensional root finding and minimisation (GSL's Brent methods) for
// the fits of this layer, with GSL's abort-on-error handler switched off and
// every failure turned into cdrheo::Error.
#include <functional>

#include <gsl/gsl_errno.h>

namespace cdrheo::theory {

// GSL reports errors through a handler that aborts by default; while one of
// these lives, every status is checked by the caller instead.
struct GslHandlerOff {
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  GslHandlerOff() = default;
  GslHandlerOff(const GslHandlerOff&) = delete;
  GslHandlerOff& operator=(const GslHandlerOff&) = delete;
  ~GslHandlerOff() { gsl_set_error_handler(old); }
};

// Root of a continuous g with g(lo), g(hi) of opposite signs, by Brent's
// method, to a bracket of relative width rel_tol. An exception thrown by g
// is rethrown here (it never unwinds through GSL's C frames); cdrheo::Error
// naming `what` if the root finding fails.
double brent_root(const std::function<double(double)>& g, double lo, double hi, const char* what,
                  double rel_tol = 1e-14);

// Minimum of a continuous h on [lo, hi], given an interior mid with
// h(mid) < h(lo) and h(mid) < h(hi), by Brent's method to a bracket width
// abs_tol (plus 1e-12 relative), or the best point after 100 iterations
// (where h is flat to round-off). Exceptions of h as for brent_root.
struct Minimum1d {
  double x = 0, value = 0;
};
Minimum1d brent_minimum(const std::function<double(double)>& h, double lo, double mid, double hi, double abs_tol,
                        const char* what);

}  // namespace cdrheo::theory
