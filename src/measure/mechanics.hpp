#pragma once
// Read-only measurements on the grain and contact state (HOOMD "computes").
// Conventions (docs/conventions.md): compression positive,
//   Sigma = (1/A) [ sum_i m_i v~_i (x) v~_i + sum_c l_c (x) f_c ],
// l_c = x_j - x_i (image-aware), f_c = force of i on j = impulse / dt.
#include "contact/contact_set.hpp"
#include "core/grains.hpp"

namespace cdrheo {

struct Tensor2 {
  double xx = 0, xy = 0, yx = 0, yy = 0;
  Tensor2& operator+=(const Tensor2& o) {
    xx += o.xx; xy += o.xy; yx += o.yx; yy += o.yy;
    return *this;
  }
  Tensor2 operator*(double s) const { return {xx * s, xy * s, yx * s, yy * s}; }
  // Invariants of the symmetrised tensor (the antisymmetric part carries no
  // power in steady state and vanishes for mu = 0).
  double pressure() const { return 0.5 * (xx + yy); }
  double shear_stress() const { return -0.5 * (xy + yx); }
  double normal_difference() const { return 0.5 * (xx - yy); }  // p N1
};

// Kinetic part sum m v~ (x) v~ / A.
Tensor2 kinetic_stress(const Grains& g, double area);

// Contact part sum l (x) P / (dt A), using each contact's stored impulse.
Tensor2 contact_stress(const ContactSet& c, double dt, double area, bool friction);

// T = <v~^2> - <v~>^2 + (1/2)(<R^2 w~^2> - <R w~>^2), averages over grains.
double granular_temperature(const Grains& g, bool rotation);

// Kinetic energy of the fluctuations, sum m v~^2/2 + I w~^2/2.
double kinetic_energy(const Grains& g, bool rotation);

// Total peculiar momentum sum m v~ (x, y).
void peculiar_momentum(const Grains& g, double& px, double& py);

}  // namespace cdrheo
