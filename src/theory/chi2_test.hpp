#pragma once
// The chi-square test of a model against points with given errors.

namespace cdrheo::theory {

// P(chi2_dof >= chi2): the chance of a worse chi2 if the model and the errors
// are right (1 for dof <= 0: nothing to test).
double chi2_p_value(double chi2, int dof);

}  // namespace cdrheo::theory
