#include "core/material.hpp"

#include <numbers>

namespace cdrheo {

Grains make_grains(std::size_t n, const Material& mat, Rng& rng) {
  Grains g;
  g.resize(n);
  for (std::size_t k = 0; k < n; ++k) g.r[k] = rng.uniform(mat.r_min(), mat.r_max());
  set_mass_and_inertia(g);
  return g;
}

void set_mass_and_inertia(Grains& g) {
  for (std::size_t k = 0; k < g.size(); ++k) {
    g.m[k] = disk_mass(g.r[k]);
    g.inv_m[k] = 1.0 / g.m[k];
    g.inv_I[k] = 1.0 / disk_inertia(g.r[k]);
  }
}

double total_disk_area(const Grains& g) {
  double a = 0.0;
  for (double r : g.r) a += std::numbers::pi * r * r;
  return a;
}

}  // namespace cdrheo
