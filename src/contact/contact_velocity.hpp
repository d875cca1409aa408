#pragma once
// The contact velocity u = H v, one definition for the solver (nlgs.cpp) and
// for everything that measures it (the energy ledger of simple shear, the
// fc2d adapter): the velocity of grain b relative to grain a at their contact
// point, along the normal n (a -> b) and along t = (-n_y, n_x), the spins
// included:
//   u_n = (v_b - v_a).n
//   u_t = (v_b - v_a).t - w_a r_a - w_b r_b
// No bias: each caller adds its own to these (gap / dt, affine flow), last,
// so every user forms the sum in the same order and gets the same bits.
// Inline and on plain numbers, so the NLGS inner loop compiles as before.
#include <cstdint>

#include "core/grains.hpp"

namespace cdrheo {

struct RelativeVelocity {
  double dvx, dvy;  // v_b - v_a
  double nx, ny;    // unit normal a -> b

  double normal() const { return dvx * nx + dvy * ny; }
  // wa, ra, wb, rb: spins and radii of a and b.
  double tangential(double wa, double ra, double wb, double rb) const {
    return -dvx * ny + dvy * nx - wa * ra - wb * rb;
  }
};

inline RelativeVelocity relative_velocity(const double* vx, const double* vy, std::uint32_t a, std::uint32_t b,
                                          double nx, double ny) {
  return {vx[b] - vx[a], vy[b] - vy[a], nx, ny};
}

inline RelativeVelocity relative_velocity(const Grains& g, std::uint32_t a, std::uint32_t b, double nx, double ny) {
  return relative_velocity(g.vx.data(), g.vy.data(), a, b, nx, ny);
}

}  // namespace cdrheo
