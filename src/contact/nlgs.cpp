#include "contact/nlgs.hpp"

#include <algorithm>
#include <cmath>

namespace cdrheo {

void prepare_delassus(ContactSet& c, const Grains& g, bool friction) {
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto a = c.i[k], b = c.j[k];
    const double wn = g.inv_m[a] + g.inv_m[b];
    c.inv_wn[k] = wn > 0 ? 1.0 / wn : 0.0;
    if (friction) {
      const double wt = wn + g.r[a] * g.r[a] * g.inv_I[a] + g.r[b] * g.r[b] * g.inv_I[b];
      c.inv_wt[k] = wt > 0 ? 1.0 / wt : 0.0;
    }
  }
}

void apply_impulses(const ContactSet& c, Grains& g, bool friction) {
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto a = c.i[k], b = c.j[k];
    const double nx = c.nx[k], ny = c.ny[k];
    double px = c.pn[k] * nx, py = c.pn[k] * ny;
    if (friction) {
      px -= c.pt[k] * ny;  // t = (-ny, nx)
      py += c.pt[k] * nx;
      g.w[a] -= g.r[a] * c.pt[k] * g.inv_I[a];
      g.w[b] -= g.r[b] * c.pt[k] * g.inv_I[b];
    }
    g.vx[a] -= px * g.inv_m[a];
    g.vy[a] -= py * g.inv_m[a];
    g.vx[b] += px * g.inv_m[b];
    g.vy[b] += py * g.inv_m[b];
  }
}

namespace {

template <bool Friction>
SolveResult sweep_until_converged(ContactSet& c, Grains& g, const SolverParams& p, double om, int first_sweep,
                                  int last_sweep) {
  const std::size_t nc = c.size();
  const std::uint32_t* ci = c.i.data();
  const std::uint32_t* cj = c.j.data();
  const double* nxs = c.nx.data();
  const double* nys = c.ny.data();
  const double* bn = c.bias_n.data();
  const double* bt = c.bias_t.data();
  const double* iwn = c.inv_wn.data();
  const double* iwt = c.inv_wt.data();
  double* pn = c.pn.data();
  double* pt = c.pt.data();
  double* vx = g.vx.data();
  double* vy = g.vy.data();
  double* w = g.w.data();
  const double* r = g.r.data();
  const double* im = g.inv_m.data();
  const double* iI = g.inv_I.data();
  const double mu = p.mu;

  SolveResult res;
  res.converged = false;
  for (int sweep = first_sweep; sweep <= last_sweep; ++sweep) {
    double sum_dp = 0.0, sum_p = 0.0;
    for (std::size_t k = 0; k < nc; ++k) {
      const std::uint32_t a = ci[k], b = cj[k];
      const double nx = nxs[k], ny = nys[k];
      const double dvx = vx[b] - vx[a], dvy = vy[b] - vy[a];
      const double un = dvx * nx + dvy * ny + bn[k];
      const double pn_old = pn[k];
      const double pn_new = std::max(0.0, pn_old - om * un * iwn[k]);
      const double dpn = pn_new - pn_old;
      double dpx = dpn * nx, dpy = dpn * ny;
      if constexpr (Friction) {
        const double ut = -dvx * ny + dvy * nx - w[a] * r[a] - w[b] * r[b] + bt[k];
        const double bound = mu * pn_new;
        const double pt_old = pt[k];
        const double pt_new = std::clamp(pt_old - om * ut * iwt[k], -bound, bound);
        const double dpt = pt_new - pt_old;
        pt[k] = pt_new;
        dpx -= dpt * ny;
        dpy += dpt * nx;
        w[a] -= r[a] * dpt * iI[a];
        w[b] -= r[b] * dpt * iI[b];
        sum_dp += std::abs(dpt);
        sum_p += std::abs(pt_new);
      }
      pn[k] = pn_new;
      vx[a] -= dpx * im[a];
      vy[a] -= dpy * im[a];
      vx[b] += dpx * im[b];
      vy[b] += dpy * im[b];
      sum_dp += std::abs(dpn);
      sum_p += pn_new;
    }
    res.sweeps = sweep;
    res.residual = sum_p > 0 ? sum_dp / sum_p : 0.0;
    if (sum_dp <= p.tol * sum_p) {
      res.converged = true;
      break;
    }
  }
  return res;
}

template <bool Friction>
SolveResult solve(ContactSet& c, Grains& g, const SolverParams& p) {
  if (p.relax == 1.0) return sweep_until_converged<Friction>(c, g, p, 1.0, 1, p.max_sweeps);
  // Over-relaxation speeds up the usual step but can cycle on a hard one
  // (seen with friction): after a quarter of the cap, finish with plain
  // Gauss-Seidel from where it got to. Deterministic either way.
  const int relaxed = std::max(1, p.max_sweeps / 4);
  SolveResult r = sweep_until_converged<Friction>(c, g, p, p.relax, 1, relaxed);
  if (r.converged || relaxed >= p.max_sweeps) return r;
  return sweep_until_converged<Friction>(c, g, p, 1.0, relaxed + 1, p.max_sweeps);
}

}  // namespace

SolveResult nlgs_solve(ContactSet& c, Grains& g, const SolverParams& p) {
  if (c.size() == 0) return {};
  return p.mu > 0 ? solve<true>(c, g, p) : solve<false>(c, g, p);
}

}  // namespace cdrheo
