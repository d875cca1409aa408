#include "measure/mechanics.hpp"

namespace cdrheo {

Tensor2 kinetic_stress(const Grains& g, double area) {
  Tensor2 s;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double m = g.m[k], vx = g.vx[k], vy = g.vy[k];
    s.xx += m * vx * vx;
    s.xy += m * vx * vy;
    s.yy += m * vy * vy;
  }
  s.yx = s.xy;
  return s * (1.0 / area);
}

Tensor2 contact_stress(const ContactSet& c, double dt, double area, bool friction) {
  Tensor2 s;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double nx = c.nx[k], ny = c.ny[k];
    double px = c.pn[k] * nx, py = c.pn[k] * ny;
    if (friction) {
      px -= c.pt[k] * ny;
      py += c.pt[k] * nx;
    }
    const double lx = c.dist[k] * nx, ly = c.dist[k] * ny;
    s.xx += lx * px;
    s.xy += lx * py;
    s.yx += ly * px;
    s.yy += ly * py;
  }
  return s * (1.0 / (dt * area));
}

double granular_temperature(const Grains& g, bool rotation) {
  const std::size_t n = g.size();
  if (n == 0) return 0.0;
  double sv2 = 0, svx = 0, svy = 0, sr2w2 = 0, srw = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sv2 += g.vx[k] * g.vx[k] + g.vy[k] * g.vy[k];
    svx += g.vx[k];
    svy += g.vy[k];
    if (rotation) {
      const double rw = g.r[k] * g.w[k];
      sr2w2 += rw * rw;
      srw += rw;
    }
  }
  const double inv = 1.0 / static_cast<double>(n);
  double t = sv2 * inv - (svx * inv) * (svx * inv) - (svy * inv) * (svy * inv);
  if (rotation) t += 0.5 * (sr2w2 * inv - (srw * inv) * (srw * inv));
  return t;
}

double kinetic_energy(const Grains& g, bool rotation) {
  double e = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    e += 0.5 * g.m[k] * (g.vx[k] * g.vx[k] + g.vy[k] * g.vy[k]);
    if (rotation && g.inv_I[k] > 0) e += 0.5 * g.w[k] * g.w[k] / g.inv_I[k];
  }
  return e;
}

void peculiar_momentum(const Grains& g, double& px, double& py) {
  px = py = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    px += g.m[k] * g.vx[k];
    py += g.m[k] * g.vy[k];
  }
}

}  // namespace cdrheo
