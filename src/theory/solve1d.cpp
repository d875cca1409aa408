#include "theory/solve1d.hpp"

#include <gsl/gsl_min.h>
#include <gsl/gsl_roots.h>

#include <exception>
#include <limits>
#include <string>

#include "base/error.hpp"

namespace cdrheo::theory {

namespace {

// The gsl_function of a std::function: an exception is caught and kept,
// GSL sees a NaN (and stops), and the caller rethrows it.
struct Callback {
  const std::function<double(double)>* f;
  std::exception_ptr error;

  gsl_function gsl() {
    gsl_function F;
    F.function = [](double x, void* ctx) {
      auto& c = *static_cast<Callback*>(ctx);
      try {
        return (*c.f)(x);
      } catch (...) {
        c.error = std::current_exception();
        return std::numeric_limits<double>::quiet_NaN();
      }
    };
    F.params = this;
    return F;
  }
};

void finish(const Callback& cb, int status, const char* what, const char* step) {
  if (cb.error) std::rethrow_exception(cb.error);
  if (status != GSL_SUCCESS) throw Error(std::string(what) + ": " + step + " failed (" + gsl_strerror(status) + ")");
}

}  // namespace

double brent_root(const std::function<double(double)>& g, double lo, double hi, const char* what, double rel_tol) {
  GslHandlerOff guard;
  Callback cb{&g, nullptr};
  gsl_function F = cb.gsl();
  gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  int status = gsl_root_fsolver_set(solver, &F, lo, hi);
  double root = lo;
  bool done = false;
  for (int it = 0; status == GSL_SUCCESS && !done && it < 200; ++it) {
    status = gsl_root_fsolver_iterate(solver);
    if (status != GSL_SUCCESS) break;
    root = gsl_root_fsolver_root(solver);
    const int test =
        gsl_root_test_interval(gsl_root_fsolver_x_lower(solver), gsl_root_fsolver_x_upper(solver), 0.0, rel_tol);
    done = test == GSL_SUCCESS || F.function(root, &cb) == 0;
  }
  if (status == GSL_SUCCESS && !done) status = GSL_EMAXITER;
  gsl_root_fsolver_free(solver);
  finish(cb, status, what, "root finding");
  return root;
}

Minimum1d brent_minimum(const std::function<double(double)>& h, double lo, double mid, double hi, double abs_tol,
                        const char* what) {
  GslHandlerOff guard;
  Callback cb{&h, nullptr};
  gsl_function F = cb.gsl();
  gsl_min_fminimizer* solver = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  int status = gsl_min_fminimizer_set(solver, &F, mid, lo, hi);
  bool done = false;
  for (int it = 0; status == GSL_SUCCESS && !done && it < 100; ++it) {
    status = gsl_min_fminimizer_iterate(solver);
    if (status != GSL_SUCCESS) break;
    done = gsl_min_test_interval(gsl_min_fminimizer_x_lower(solver), gsl_min_fminimizer_x_upper(solver), abs_tol,
                                 1e-12) == GSL_SUCCESS;
  }
  const Minimum1d m{gsl_min_fminimizer_x_minimum(solver), gsl_min_fminimizer_f_minimum(solver)};
  gsl_min_fminimizer_free(solver);
  finish(cb, status, what, "minimisation");
  return m;
}

}  // namespace cdrheo::theory
