#include "scene/packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "contact/contact_set.hpp"
#include "contact/nlgs.hpp"
#include "contact/verlet_list.hpp"
#include "base/error.hpp"
#include "base/format.hpp"
#include "core/grain_order.hpp"
#include "core/rng.hpp"

namespace cdrheo {

namespace {

// Random sequential insertion with a coarse grid of already placed grains.
void insert_randomly(Grains& g, const LeesEdwardsCell& cell, Rng& rng) {
  const double L = cell.L();
  const double rmax = *std::max_element(g.r.begin(), g.r.end());
  const int nc = std::max(1, static_cast<int>(L / (2 * rmax)));
  const double cs = L / nc;
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(nc) * nc);
  auto cell_of = [&](double v) { return std::clamp(static_cast<int>((v + L / 2) / cs), 0, nc - 1); };
  const long max_tries = 100000;
  for (std::uint32_t k = 0; k < g.size(); ++k) {
    bool placed = false;
    for (long t = 0; t < max_tries && !placed; ++t) {
      const double x = rng.uniform(-L / 2, L / 2), y = rng.uniform(-L / 2, L / 2);
      const int cx = cell_of(x), cy = cell_of(y);
      bool ok = true;
      for (int dy = -1; dy <= 1 && ok; ++dy)
        for (int dx = -1; dx <= 1 && ok; ++dx) {
          const int col = ((cx + dx) % nc + nc) % nc, row = ((cy + dy) % nc + nc) % nc;
          for (std::uint32_t o : grid[row * nc + col]) {
            const Separation s = cell.separation(x, y, g.x[o], g.y[o]);
            const double rr = g.r[k] + g.r[o];
            if (s.dx * s.dx + s.dy * s.dy < rr * rr) { ok = false; break; }
          }
        }
      if (nc < 3) {  // tiny cells: the 3x3 stencil may repeat cells; check all
        for (std::uint32_t o = 0; o < k && ok; ++o) {
          const Separation s = cell.separation(x, y, g.x[o], g.y[o]);
          const double rr = g.r[k] + g.r[o];
          ok = s.dx * s.dx + s.dy * s.dy >= rr * rr;
        }
      }
      if (ok) {
        g.x[k] = x;
        g.y[k] = y;
        grid[cy * nc + cx].push_back(k);
        placed = true;
      }
    }
    if (!placed) throw Error("random insertion failed at grain " + std::to_string(k));
  }
}

// Largest overlap over the listed pairs (0 when none overlaps).
double listed_overlap(const Grains& g, const LeesEdwardsCell& cell, const VerletList& verlet) {
  double worst = 0.0;
  for (std::uint64_t p : verlet.pairs()) {
    const auto a = static_cast<std::uint32_t>(p >> 32), b = static_cast<std::uint32_t>(p & 0xffffffffu);
    const Separation s = cell.separation(g.x[a], g.y[a], g.x[b], g.y[b]);
    worst = std::max(worst, g.r[a] + g.r[b] - std::sqrt(s.dx * s.dx + s.dy * s.dy));
  }
  return worst;
}

// One projection over the pairs of the list: find displacements (as
// velocities with dt = 1) that close every overlap, g + u_n >= 0, weighted by
// the masses; apply them and record them in the list's Verlet criterion.
SolveResult project(Grains& g, const LeesEdwardsCell& cell, VerletList& verlet, ContactSet& c,
                    const SolverParams& sp, double max_move) {
  const auto& pairs = verlet.pairs();
  c.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto a = static_cast<std::uint32_t>(pairs[k] >> 32);
    const auto b = static_cast<std::uint32_t>(pairs[k] & 0xffffffffu);
    c.i[k] = a;
    c.j[k] = b;
    const Separation s = cell.separation(g.x[a], g.y[a], g.x[b], g.y[b]);
    const double d = std::sqrt(s.dx * s.dx + s.dy * s.dy);
    c.nx[k] = s.dx / d;
    c.ny[k] = s.dy / d;
    c.dist[k] = d;
    c.gap[k] = d - g.r[a] - g.r[b];
    c.bias_n[k] = c.gap[k];
    c.pn[k] = 0.0;
  }
  prepare_delassus(c, g, false);
  std::fill(g.vx.begin(), g.vx.end(), 0.0);
  std::fill(g.vy.begin(), g.vy.end(), 0.0);
  const SolveResult res = nlgs_solve(c, g, sp);
  // Near jamming the projection problem has no solution and impulses grow;
  // capping the move keeps a grain from jumping past neighbours it does not see.
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double d = std::hypot(g.vx[k], g.vy[k]);
    const double s = d > max_move ? max_move / d : 1.0;
    g.vx[k] *= s;
    g.vy[k] *= s;
    g.x[k] += g.vx[k];
    g.y[k] += g.vy[k];
    cell.wrap(g.x[k], g.y[k]);
  }
  verlet.note_step(g, 1.0, 0.0);
  std::fill(g.vx.begin(), g.vx.end(), 0.0);
  std::fill(g.vy.begin(), g.vy.end(), 0.0);
  return res;
}

}  // namespace

double max_overlap(const Grains& g, const LeesEdwardsCell& cell) {
  VerletList v(0.0);
  v.build(g, cell);
  return listed_overlap(g, cell, v);
}

Packing make_packing(std::size_t n, double nu, const Material& mat, std::uint64_t seed,
                     const PackingOptions& opt) {
  if (n < 1) throw Error("number of grains must be at least 1");
  if (!(nu > 0 && nu < 0.9)) throw Error("packing fraction " + fmt(nu) + " is outside (0, 0.9)");
  Rng rng(seed);
  Grains g = make_grains(n, mat, rng);
  const std::vector<double> r_final = g.r;
  const double L = std::sqrt(total_disk_area(g) / nu);
  Packing out{Grains{}, LeesEdwardsCell(L), 0};
  const LeesEdwardsCell& cell = out.cell;

  const double nu0 = std::min(nu, opt.insert_fraction);
  auto scale_radii = [&](double nu_now) {
    const double s = std::sqrt(nu_now / nu);
    for (std::size_t k = 0; k < n; ++k) g.r[k] = s * r_final[g.id[k]];
    set_mass_and_inertia(g);
  };
  scale_radii(nu0);
  insert_randomly(g, cell, rng);
  // Grains in spatial memory order for the projections (neighbours on nearby
  // cache lines: 1.3x faster at N = 1e5); handed out in id order again.
  const int cols = std::max(1, static_cast<int>(std::floor(L / (2 * mat.mean_diameter()))));
  permute_grains(g, spatial_order(g, {-L / 2, -L / 2, L, L, cols, cols}));

  VerletList verlet(0.05 * mat.mean_diameter());
  ContactSet c;
  const double tol = opt.overlap_tol * mat.mean_diameter();
  const double max_move = 0.4 * verlet.skin();  // keeps each projection within the pair list
  SolverParams fast, tight;
  fast.tol = opt.fast_tol;
  fast.relax = opt.fast_relax;
  fast.max_sweeps = tight.max_sweeps = 5000;
  tight.tol = opt.tight_tol;
  // Projects until overlaps are below tol; false if it does not get there.
  // One list serves the overlap checks and projections of a stage (the
  // radii change only between stages) until the Verlet criterion says a
  // pair may have come within contact unseen.
  auto relax = [&](const SolverParams& sp) {
    for (int it = 0;; ++it) {
      if (it == 0 || verlet.needs_rebuild()) verlet.build(g, cell);
      if (listed_overlap(g, cell, verlet) <= tol) return true;
      if (it == opt.max_projections) return false;
      out.sweeps += project(g, cell, verlet, c, sp, max_move).sweeps;
      ++out.projections;
    }
  };
  // Cheap projections first; a stage they cannot relax is redone from its
  // start with tight ones; a stage neither relaxes is undone.
  auto relax_stage = [&](double nu_stage) {
    const Grains start = g;
    scale_radii(nu_stage);
    if (relax(fast)) return true;
    ++out.tight_stages;
    g = start;
    scale_radii(nu_stage);
    if (relax(tight)) return true;
    g = start;
    return false;
  };
  if (!relax_stage(nu0)) throw Error("random insertion left overlaps the projections cannot remove");
  // Grow in stages; a stage that cannot be relaxed is undone and retried
  // with half the growth, until the growth step is negligible (jammed).
  double nu_now = nu0, step = opt.growth_step;
  while (nu_now < nu) {
    const double nu_try = std::min(nu, nu_now + step);
    if (relax_stage(nu_try)) {
      nu_now = nu_try;
      continue;
    }
    step /= 2;
    if (step < opt.min_growth_step)
      throw Error("cannot reach packing fraction " + fmt(nu) + ": the packing jams at nu = " + fmt(nu_now) +
                  " (random close packing is near 0.84 for this polydispersity)");
  }
  out.grains = in_id_order(g);
  return out;
}

}  // namespace cdrheo
