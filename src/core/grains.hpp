#pragma once
// Grain state in structure-of-arrays form (HOOMD-style: the state lives here,
// the integrator advances it, measurements only read it).
//
// Velocities are *peculiar* in simple shear (v~ = v - gamma_dot*y*x_hat) and
// angular velocities are the fluctuation about the streaming rotation
// (w~ = omega - omega_0, omega_0 = -gamma_dot/2); see docs/conventions.md.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cdrheo {

struct Grains {
  std::vector<double> x, y;     // centre positions
  std::vector<double> vx, vy;   // (peculiar) translational velocities
  std::vector<double> w;        // (fluctuating) angular velocity, z out of plane
  std::vector<double> r;        // radius
  std::vector<double> m;        // mass m = 4 r^2
  std::vector<double> inv_m;    // 1/m (0 for a fixed grain)
  std::vector<double> inv_I;    // 1/I, I = m r^2 / 2 (0 for a fixed grain)
  std::vector<std::uint32_t> id;  // identity, stable under reordering

  std::size_t size() const { return r.size(); }
  void resize(std::size_t n) {
    for (auto* v : {&x, &y, &vx, &vy, &w, &r, &m, &inv_m, &inv_I}) v->assign(n, 0.0);
    id.resize(n);
    for (std::size_t k = 0; k < n; ++k) id[k] = static_cast<std::uint32_t>(k);
  }
};

}  // namespace cdrheo
