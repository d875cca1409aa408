#include "scene/incline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <utility>

#include "base/error.hpp"
#include "base/format.hpp"
#include "core/rng.hpp"

namespace cdrheo {

void check_incline_params(const InclineParams& p) {
  if (!(p.theta_deg > -90 && p.theta_deg < 90)) throw Error("incline angle " + fmt(p.theta_deg) + " deg is outside (-90, 90)");
  if (!(p.g > 0) || !std::isfinite(p.g)) throw Error("gravity g must be positive and finite");
  if (!(p.dt > 0) || !std::isfinite(p.dt)) throw Error("time step dt must be positive and finite");
  check_solver_params(p.mu, p.tol, p.max_sweeps, p.relax, p.skin, p.anderson, p.anderson_period);
}

namespace {

const InclineParams& checked(const InclineParams& p) {
  check_incline_params(p);
  return p;
}

}  // namespace

Incline::Incline(const InclineParams& p, Grains grains, PeriodicStrip strip)
    : ContactDynamicsStep(checked(p), std::move(grains)), p_(p), strip_(strip) {
  for (std::size_t k = 0; k < g_.size(); ++k) {
    if (g_.inv_m[k] == 0.0) {
      if (g_.inv_I[k] != 0.0) throw Error("grain " + std::to_string(k) + " has infinite mass but finite inertia");
      g_.vx[k] = g_.vy[k] = g_.w[k] = 0.0;
      ++n_fixed_;
    }
    strip_.wrap(g_.x[k]);
  }
  if (!frictional()) std::fill(g_.w.begin(), g_.w.end(), 0.0);
  set_angle_deg(p_.theta_deg);
}

void Incline::set_angle_deg(double theta_deg) {
  if (!(theta_deg > -90 && theta_deg < 90)) throw Error("incline angle " + fmt(theta_deg) + " deg is outside (-90, 90)");
  p_.theta_deg = theta_deg;
  if (theta_deg == 0.0) {  // exact: the settling and the free-fall test rely on it
    gx_ = 0.0;
    gy_ = -p_.g;
  } else {
    const double th = theta_deg * std::numbers::pi / 180.0;
    gx_ = p_.g * std::sin(th);
    gy_ = -p_.g * std::cos(th);
  }
}

void Incline::set_dt(double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) throw Error("time step dt must be positive and finite");
  p_.dt = dt;
}

void Incline::set_tol(double tol) {
  if (!(tol > 0) || !std::isfinite(tol)) throw Error("NLGS tolerance must be positive and finite");
  p_.tol = tol;
  solver_.tol = tol;
}

// The Verlet criterion looks back (displacements so far); a pair missed by
// the list could also close during the coming step, by at most 2 dt
// (v_max + g dt) before the impulses act. Rebuilding when that would exceed
// the skin keeps every pair that can touch in the solver even when a grain
// moves a good fraction of the skin per step (deposition, fast surface).
bool Incline::needs_rebuild() const {
  double v2 = 0.0;
  for (std::size_t k = 0; k < g_.size(); ++k) v2 = std::max(v2, g_.vx[k] * g_.vx[k] + g_.vy[k] * g_.vy[k]);
  const double ahead = p_.dt * (std::sqrt(v2) + p_.dt * p_.g);
  return verlet_.needs_rebuild() || 2.0 * (verlet_.max_displacement() + ahead) >= verlet_.skin();
}

// New pair list without the pairs of two fixed grains (their impulse could
// only be zero); impulses of pairs that persist carry over (warm start).
// The solver sweeps contacts in the order stored: from the top of the pile
// down (by the height of the contact point at the rebuild), so one sweep
// carries a change of load all the way down the pile.
void Incline::rebuild_contacts() {
  verlet_.build(g_, strip_);
  const auto& pairs = verlet_.pairs();
  // Old contacts by key, for the warm start.
  std::vector<std::pair<std::uint64_t, std::size_t>> old(c_.size());
  for (std::size_t k = 0; k < c_.size(); ++k) old[k] = {(static_cast<std::uint64_t>(c_.i[k]) << 32) | c_.j[k], k};
  std::sort(old.begin(), old.end());
  struct Entry {
    std::uint32_t i, j;
    double pn, pt;
  };
  std::vector<Entry> fresh;
  std::vector<std::pair<double, std::size_t>> height;  // of the contact point (doubled), key-order position
  fresh.reserve(pairs.size());
  height.reserve(pairs.size());
  std::size_t o = 0;
  for (const std::uint64_t key : pairs) {
    const auto a = static_cast<std::uint32_t>(key >> 32), b = static_cast<std::uint32_t>(key & 0xffffffffu);
    if (g_.inv_m[a] == 0.0 && g_.inv_m[b] == 0.0) continue;
    Entry e{a, b, 0.0, 0.0};
    while (o < old.size() && old[o].first < key) ++o;
    if (o < old.size() && old[o].first == key) {
      e.pn = c_.pn[old[o].second];
      e.pt = c_.pt[old[o].second];
    }
    height.push_back({g_.y[a] + g_.y[b], fresh.size()});
    fresh.push_back(e);
  }
  // Equal heights keep the key order (the position breaks the tie).
  if (p_.contact_order > 0)
    std::sort(height.begin(), height.end(), [](const auto& x, const auto& y) {
      return x.first > y.first || (x.first == y.first && x.second < y.second);
    });
  else if (p_.contact_order < 0)
    std::sort(height.begin(), height.end());
  c_.resize(fresh.size());
  for (std::size_t k = 0; k < fresh.size(); ++k) {
    const Entry& e = fresh[height[k].second];
    c_.i[k] = e.i;
    c_.j[k] = e.j;
    c_.pn[k] = e.pn;
    c_.pt[k] = e.pt;
  }
  prepare_delassus(c_, g_, frictional());
}

void Incline::contact_geometry() {
  const double inv_dt = 1.0 / p_.dt;
  double min_gap = 0.0;
  for (std::size_t k = 0; k < c_.size(); ++k) {
    const auto a = c_.i[k], b = c_.j[k];
    const Separation s = strip_.separation(g_.x[a], g_.y[a], g_.x[b], g_.y[b]);
    const double d = std::sqrt(s.dx * s.dx + s.dy * s.dy);
    const double gap = d - g_.r[a] - g_.r[b];
    c_.nx[k] = s.dx / d;
    c_.ny[k] = s.dy / d;
    c_.dist[k] = d;
    c_.gap[k] = gap;
    c_.dy[k] = s.dy;
    c_.bias_n[k] = gap * inv_dt;  // Signorini with gap anticipation: gap + dt u_n >= 0
    c_.bias_t[k] = 0.0;           // no affine flow, no streaming rotation
    min_gap = std::min(min_gap, gap);
  }
  last_.min_gap = min_gap;
  last_.contacts = c_.size();
}

void Incline::free_flight() {
  const double dvx = p_.dt * gx_, dvy = p_.dt * gy_;
  for (std::size_t k = 0; k < g_.size(); ++k) {
    if (g_.inv_m[k] == 0.0) continue;
    g_.vx[k] += dvx;
    g_.vy[k] += dvy;
  }
}

void Incline::after_solve() {
  std::size_t active = 0;
  for (std::size_t k = 0; k < c_.size(); ++k) active += c_.pn[k] > 0;
  last_.active = active;
}

void Incline::integrate() {
  const double dt = p_.dt;
  for (std::size_t k = 0; k < g_.size(); ++k) {
    if (g_.inv_m[k] == 0.0) continue;  // fixed: never moves, not even by round-off
    g_.x[k] += dt * g_.vx[k];
    g_.y[k] += dt * g_.vy[k];
    strip_.wrap(g_.x[k]);
  }
  verlet_.note_step(g_, dt, 0.0);
  time_ += dt;
}

double Incline::kinetic_energy() const {
  double e = 0.0;
  const bool rot = frictional();
  for (std::size_t k = 0; k < g_.size(); ++k) {
    if (g_.inv_m[k] == 0.0) continue;
    e += 0.5 * g_.m[k] * (g_.vx[k] * g_.vx[k] + g_.vy[k] * g_.vy[k]);
    if (rot) e += 0.5 * g_.w[k] * g_.w[k] / g_.inv_I[k];
  }
  return e;
}

double Incline::flow_rate() const {
  double q = 0.0;
  for (std::size_t k = 0; k < g_.size(); ++k)
    if (g_.inv_m[k] != 0.0) q += g_.r[k] * g_.r[k] * g_.vx[k];
  return std::numbers::pi * q / strip_.Lx();
}

// ---- Building a pile ---------------------------------------------------------

Grains make_rough_base(double Lx, const Material& mat, Rng& rng) {
  const double D = mat.mean_diameter();
  const long n = std::lround(Lx / D);
  if (n < 3) throw Error("strip width " + fmt(Lx) + " holds fewer than 3 base grains");
  Grains g;
  g.resize(static_cast<std::size_t>(n));
  for (int attempt = 0; attempt < 100000; ++attempt) {
    double sum = 0.0;
    for (long k = 0; k + 1 < n; ++k) {
      g.r[k] = rng.uniform(mat.r_min(), mat.r_max());
      sum += 2.0 * g.r[k];
    }
    const double last = 0.5 * (Lx - sum);
    if (last < mat.r_min() || last > mat.r_max()) continue;
    g.r[n - 1] = last;
    // Touching neighbours: centres one sum of radii apart, the first disk's
    // left edge at x = 0, so the last one's right edge is at Lx.
    double x = g.r[0];
    for (long k = 0; k < n; ++k) {
      if (k > 0) x += g.r[k - 1] + g.r[k];
      g.x[k] = x;
      g.y[k] = 0.0;
    }
    set_mass_and_inertia(g);
    for (long k = 0; k < n; ++k) g.inv_m[k] = g.inv_I[k] = 0.0;
    return g;
  }
  throw Error("could not close a base of " + std::to_string(n) + " grains over a width " + fmt(Lx));
}

std::size_t pile_grain_count(const PileOptions& opt, const Material& mat) {
  const double D = mat.mean_diameter();
  const double n = opt.nu_fill * opt.Lx_D * D * opt.H_D * D / (std::numbers::pi * mat.mean_r2());
  return static_cast<std::size_t>(std::max(1.0, std::round(n)));
}

namespace {

// Random sequential insertion of the mobile grains (radii given) in the
// column y in [y_lo, y_lo + height], periodic in x, no overlaps.
void insert_in_column(Grains& g, std::size_t first, const PeriodicStrip& strip, double y_lo, double height, Rng& rng) {
  const double Lx = strip.Lx();
  double rmax = 0;
  for (std::size_t k = first; k < g.size(); ++k) rmax = std::max(rmax, g.r[k]);
  const int ncx = std::max(1, static_cast<int>(Lx / (2 * rmax)));
  const int ncy = std::max(1, static_cast<int>(height / (2 * rmax)));
  const double csx = Lx / ncx, csy = height / ncy;
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(ncx) * ncy);
  auto col = [&](double x) { return std::clamp(static_cast<int>(x / csx), 0, ncx - 1); };
  auto row = [&](double y) { return std::clamp(static_cast<int>((y - y_lo) / csy), 0, ncy - 1); };
  const long max_tries = 1000000;
  for (std::size_t k = first; k < g.size(); ++k) {
    bool placed = false;
    for (long t = 0; t < max_tries && !placed; ++t) {
      const double x = rng.uniform(0.0, Lx), y = rng.uniform(y_lo, y_lo + height);
      const int cx = col(x), cy = row(y);
      bool ok = true;
      for (int dy = -1; dy <= 1 && ok; ++dy) {
        const int rr = cy + dy;
        if (rr < 0 || rr >= ncy) continue;
        int seen[3], nseen = 0;
        for (int dx = -1; dx <= 1 && ok; ++dx) {
          const int cc = ((cx + dx) % ncx + ncx) % ncx;
          if (std::find(seen, seen + nseen, cc) != seen + nseen) continue;
          seen[nseen++] = cc;
          for (std::uint32_t o : grid[rr * ncx + cc]) {
            const Separation s = strip.separation(x, y, g.x[o], g.y[o]);
            const double rs = g.r[k] + g.r[o];
            if (s.dx * s.dx + s.dy * s.dy < rs * rs) {
              ok = false;
              break;
            }
          }
        }
      }
      if (ok) {
        g.x[k] = x;
        g.y[k] = y;
        grid[cy * ncx + cx].push_back(static_cast<std::uint32_t>(k));
        placed = true;
      }
    }
    if (!placed) throw Error("random insertion in the deposition column failed at grain " + std::to_string(k));
  }
}

// The mobile grains from the top down, then the base (positions, radii,
// masses; the velocities zero).
Grains top_down_on_base(const Grains& mob, const Grains& base) {
  const std::size_t n = mob.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return mob.y[a] > mob.y[b]; });
  Grains g;
  g.resize(n + base.size());
  auto copy = [&](const Grains& from, std::size_t src, std::size_t dst) {
    g.x[dst] = from.x[src];
    g.y[dst] = from.y[src];
    g.r[dst] = from.r[src];
    g.m[dst] = from.m[src];
    g.inv_m[dst] = from.inv_m[src];
    g.inv_I[dst] = from.inv_I[src];
  };
  for (std::size_t k = 0; k < n; ++k) copy(mob, order[k], k);
  for (std::size_t k = 0; k < base.size(); ++k) copy(base, k, n + k);
  return g;
}

}  // namespace

Incline make_settled_pile(const PileOptions& opt, const InclineParams& params, const Material& mat,
                          std::uint64_t seed, PileInfo* info) {
  if (!(opt.Lx_D > 0) || !(opt.H_D > 0)) throw Error("pile width and height must be positive");
  if (!(opt.nu_fill > 0 && opt.nu_fill < 0.9)) throw Error("fill packing fraction must be in (0, 0.9)");
  if (!(opt.insert_fraction > 0 && opt.insert_fraction < 0.5))
    throw Error("insertion packing fraction must be in (0, 0.5)");
  const double D = mat.mean_diameter();
  const double Lx = opt.Lx_D * D;
  const PeriodicStrip strip(Lx);
  Rng rng(seed);
  Grains base = make_rough_base(Lx, mat, rng);
  const std::size_t n = pile_grain_count(opt, mat);
  Grains mob = make_grains(n, mat, rng);

  // The column starts where a grain of the largest radius clears the base.
  const double y_lo = 2.0 * mat.r_max() + 0.01 * D;
  const double column = total_disk_area(mob) / (opt.insert_fraction * Lx);
  insert_in_column(mob, 0, strip, y_lo, column, rng);
  double mean_y = 0;
  for (std::size_t k = 0; k < n; ++k) mean_y += mob.y[k] / static_cast<double>(n);

  InclineParams p = params;
  p.theta_deg = 0.0;  // gravity normal to the base while the pile settles
  if (opt.settle_dt > 0) p.dt = opt.settle_dt;
  if (opt.settle_tol > 0) p.tol = opt.settle_tol;
  Incline sim(p, top_down_on_base(mob, base), strip);
  const double m_mean = 4.0 * mat.mean_r2();
  const double ke_unit = m_mean * p.g * D * static_cast<double>(n);
  const double t_fall = std::sqrt(2.0 * (y_lo + column) / p.g);
  const double t_max = opt.max_settle_time > 0 ? opt.max_settle_time : 50.0 * t_fall;
  const auto check_every = std::max<std::int64_t>(1, std::llround(0.5 * std::sqrt(D / p.g) / p.dt));
  double worst = 0.0;
  double ke = 0.0;
  bool rest = false;
  while (sim.time() < t_max) {
    sim.step();
    worst = std::max(worst, -sim.last().min_gap);
    if (sim.steps() % check_every == 0 && sim.time() > t_fall) {
      ke = sim.kinetic_energy() / ke_unit;
      if (ke < opt.ke_rest) {
        rest = true;
        break;
      }
    }
  }
  sim.set_dt(params.dt);
  sim.set_tol(params.tol);
  if (!rest)
    throw Error("the deposited pile did not come to rest within t = " + fmt(t_max) + " (KE per grain " + fmt(ke) +
                " <m> g <D>, limit " + fmt(opt.ke_rest) + ")");
  if (info) {
    info->n_mobile = n;
    info->n_fixed = base.size();
    info->Lx = Lx;
    info->column_height = column;
    info->insert_mean_y = mean_y;
    info->settle_time = sim.time();
    info->settle_steps = sim.steps();
    info->ke_final = ke;
    double top = 0.0;
    for (std::size_t k = 0; k < n; ++k) top = std::max(top, sim.grains().y[k] + sim.grains().r[k]);
    info->height = top;
    info->max_overlap = worst;
  }
  return sim;
}

}  // namespace cdrheo
