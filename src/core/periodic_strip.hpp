#pragma once
// The incline's geometry, done once like LeesEdwardsCell: a strip periodic in
// x with period Lx, open in y. Every piece of code that needs a pair
// separation or puts a grain back into the strip calls this class; it is the
// one place that knows about the x-periodicity.
//
// The primitive strip is x in [0, Lx), any y. The base of fixed grains lies
// along y = 0 (src/scene/incline.hpp); gravity and the tilt are the scene's
// business, not the geometry's.
#include <cmath>

#include "core/lees_edwards.hpp"  // Separation
#include "core/nearest_integer.hpp"

namespace cdrheo {

class PeriodicStrip {
 public:
  PeriodicStrip() = default;
  explicit PeriodicStrip(double Lx) : Lx_(Lx), inv_Lx_(1.0 / Lx) {}

  double Lx() const { return Lx_; }

  // Minimum-image separation from i to j: dx reduced into [-Lx/2, Lx/2],
  // dy plain. Unique while |dx| < Lx/2, which the contact builder guarantees
  // (it refuses a strip narrower than twice its cutoff).
  Separation separation(double xi, double yi, double xj, double yj) const {
    double dx = xj - xi;
    dx -= Lx_ * nearest_integer(dx * inv_Lx_);
    return {dx, yj - yi, 0};
  }

  // Puts x back into [0, Lx); y is untouched.
  void wrap(double& x) const {
    x -= Lx_ * std::floor(x * inv_Lx_);
    // Round-off guards: x * (1/Lx) may round across an integer.
    if (x < 0) x += Lx_;
    if (x >= Lx_) x -= Lx_;  // also a tiny negative x that landed on Lx
  }
  void wrap(double& x, double& /*y*/) const { wrap(x); }

 private:
  double Lx_ = 1.0, inv_Lx_ = 1.0;
};

}  // namespace cdrheo
