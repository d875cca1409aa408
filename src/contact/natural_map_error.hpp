#pragma once
// Siconos' full error of a 2D frictional contact solution (fc2d_compute_error,
// Siconos 4.4): the natural map with rho = 1 and the De Saxce change of
// variable, per contact r - P_K(r - (u + mu |u_t| e_n)), K the Coulomb cone,
// summed in the 2-norm and divided by max(|r|, |u|, |q|) (2-norms over all
// contacts). Zero exactly at a solution of 0 <= u_n _|_ r_n >= 0,
// |r_t| <= mu r_n, r_t = -mu r_n sign(u_t) when sliding.
#include <vector>

namespace cdrheo {

struct ContactVectors {
  const std::vector<double>& n;
  const std::vector<double>& t;
};

double natural_map_error(ContactVectors r, ContactVectors u, ContactVectors q, double mu);

}  // namespace cdrheo
