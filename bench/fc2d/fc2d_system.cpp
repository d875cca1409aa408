#include "fc2d/fc2d_system.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "contact/contact_velocity.hpp"
#include "contact/nlgs.hpp"
#include "base/error.hpp"

namespace cdrheo {

Fc2dSystem make_fc2d_system(const io::Fc2dProblem& p, bool friction) {
  Fc2dSystem s;
  s.friction = friction;
  const std::size_t nb = p.bodies.size();
  const auto wall = static_cast<std::uint32_t>(nb);
  Grains& g = s.grains;
  g.resize(nb + 1);
  for (std::size_t a = 0; a < nb; ++a) {
    const auto& b = p.bodies[a];
    g.x[a] = b.x;
    g.y[a] = b.y;
    g.r[a] = b.r;
    g.m[a] = b.m;
    g.inv_m[a] = 1.0 / b.m;
    g.inv_I[a] = 1.0 / b.I;
  }
  // The wall grain: r = 0, inv_m = inv_I = 0, so it never moves and adds nothing to W.
  ContactSet& c = s.contacts;
  c.resize(p.contacts.size());
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    const auto& pc = p.contacts[k];
    const double len = std::hypot(pc.nx, pc.ny);
    if (std::abs(len - 1.0) > 1e-12 || std::abs(pc.tx + pc.ny) > 1e-12 || std::abs(pc.ty - pc.nx) > 1e-12)
      throw Error("fc2d contact " + std::to_string(k) + ": frame is not (n, t = (-n_y, n_x)) with |n| = 1");
    c.i[k] = pc.i < 0 ? wall : static_cast<std::uint32_t>(pc.i);
    c.j[k] = static_cast<std::uint32_t>(pc.j);
    c.nx[k] = pc.nx;
    c.ny[k] = pc.ny;
    c.gap[k] = pc.gap;
    c.dist[k] = pc.gap + g.r[c.i[k]] + g.r[c.j[k]];
    c.dy[k] = 0.0;
    c.bias_n[k] = 0.0;
    c.bias_t[k] = 0.0;
  }
  prepare_delassus(c, g, friction);
  reset_fc2d_system(s, p);
  return s;
}

void reset_fc2d_system(Fc2dSystem& s, const io::Fc2dProblem& p) {
  Grains& g = s.grains;
  for (std::size_t a = 0; a < p.bodies.size(); ++a) {
    g.vx[a] = p.bodies[a].vx;
    g.vy[a] = p.bodies[a].vy;
    g.w[a] = p.bodies[a].w;  // untouched by the frictionless NLGS, but part of u_t
  }
  std::fill(s.contacts.pn.begin(), s.contacts.pn.end(), 0.0);
  std::fill(s.contacts.pt.begin(), s.contacts.pt.end(), 0.0);
}

void contact_velocities(const Fc2dSystem& s, std::vector<double>& un, std::vector<double>& ut) {
  const ContactSet& c = s.contacts;
  const Grains& g = s.grains;
  un.resize(c.size());
  ut.resize(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto a = c.i[k], b = c.j[k];
    const RelativeVelocity u = relative_velocity(g, a, b, c.nx[k], c.ny[k]);
    un[k] = u.normal() + c.bias_n[k];
    ut[k] = u.tangential(g.w[a], g.r[a], g.w[b], g.r[b]) + c.bias_t[k];
  }
}

}  // namespace cdrheo
