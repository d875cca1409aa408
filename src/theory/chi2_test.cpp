#include "theory/chi2_test.hpp"

#include <gsl/gsl_cdf.h>

namespace cdrheo::theory {

double chi2_p_value(double chi2, int dof) { return dof > 0 ? gsl_cdf_chisq_Q(chi2, dof) : 1.0; }

}  // namespace cdrheo::theory
