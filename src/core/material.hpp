#pragma once
// The paper's material (docs/conventions.md): radii uniform in
// [<R>(1 - w/2), <R>(1 + w/2)], <R> = 0.7, w = 0.5; mass 4 R^2 (mass density
// phi = 4 nu / pi); moment of inertia m R^2 / 2.
#include "core/grains.hpp"
#include "core/rng.hpp"

namespace cdrheo {

struct Material {
  double mean_radius = 0.7;
  double relative_width = 0.5;  // full width of the flat distribution / <R>
  double r_min() const { return mean_radius * (1.0 - relative_width / 2.0); }
  double r_max() const { return mean_radius * (1.0 + relative_width / 2.0); }
  double mean_diameter() const { return 2.0 * mean_radius; }
  // <R^2> of the flat distribution, used for number density n pi <R^2> = nu.
  double mean_r2() const {
    const double a = r_min(), b = r_max();
    return (a * a + a * b + b * b) / 3.0;
  }
};

// Mass and inertia of a disk of radius r (unit areal density 4/pi).
inline double disk_mass(double r) { return 4.0 * r * r; }
inline double disk_inertia(double r) { return disk_mass(r) * r * r / 2.0; }

// Draws n radii from the material's distribution and sets masses and inertia.
Grains make_grains(std::size_t n, const Material& mat, Rng& rng);

// Sets m, 1/m, 1/I from r (used after radii are assigned or changed).
void set_mass_and_inertia(Grains& g);

// Sum of disk areas.
double total_disk_area(const Grains& g);

}  // namespace cdrheo
