// fc2d_siconos: the Siconos side of `make bench-peers`, part 1.
//
// Makes 2D frictional contact test problems from a pile of polydisperse disks
// settled under gravity in an open box, writes them in the plain-text
// "fc2d_disks v1" format that cdrheo's bench/peer_fc2d_cdrheo also reads, and
// solves them with Siconos numerics' fc2d NSGS (SBM storage, cold start),
// reporting the iterations, the wall and CPU seconds of each fc2d_driver call
// and Siconos' full error of the result. The format, the conventions and the
// error are described in bench/peers/README.md.
//
//   fc2d_siconos pile  OUT.txt DISKS SEED [KICK=0.5]
//   fc2d_siconos solve PROBLEM.txt SOLUTION_DIR MU_LIST TOL_LIST [MAX_ITER=200000]
//
// MU_LIST and TOL_LIST are comma-separated (e.g. 0.4,0 and 1e-4,1e-6). `solve`
// prints one row per (mu, tol) and writes the solution of each to
// SOLUTION_DIR/mu<mu>_tol<tol>.txt as "k rn rt un ut" rows (u = W r + q).
//
// Build (Debian: apt-get install libsiconos-numerics-dev):
//   g++ -O2 -std=c++17 -I/usr/include/siconos -I/usr/include/siconos/numerics
//       fc2d_siconos.cpp -o fc2d_siconos -lsiconos_numerics
#include <time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

// The Siconos headers are C; one of them uses C99's `restrict`.
#define restrict __restrict
extern "C" {
#include "FrictionContactProblem.h"
#include "Friction_cst.h"
#include "NonSmoothDrivers.h"
#include "NumericsMatrix.h"
#include "NumericsVerbose.h"
#include "SolverOptions.h"
#include "SparseBlockMatrix.h"
#include "fc2d_compute_error.h"
}
#undef restrict

namespace {

// ------------------------------------------------------------------ the problem

struct Disk {
  double x, y, r, m, inertia;
  double vx, vy, w;  // in a problem file: the free velocity
};

// Contact between `a` (-1: a fixed wall) and disk `b`; n points from a to b and
// t = (-n_y, n_x). The relative velocity of b's material point with respect to
// a's is u = v_b - v_a - (R_a w_a + R_b w_b) t (no R_a w_a term for a wall).
struct Contact {
  int a, b;
  double nx, ny, tx, ty, gap;
};

// One 2x2 block of the Delassus matrix W = H M^-1 H^T: rows (n, t) of contact
// k, columns (n, t) of contact l.
struct Block {
  int k, l;
  double nn, nt, tn, tt;
};

struct Problem {
  double width = 0, gravity = 0, dt = 0;
  std::vector<Disk> disks;
  std::vector<Contact> contacts;
  std::vector<Block> blocks;    // sorted by (k, l), both (k, l) and (l, k) present
  std::vector<double> qn, qt;   // q = H v_free, per contact
};

[[noreturn]] void die(const std::string& why) { throw std::runtime_error(why); }

// The 2x3 Jacobian of contact c with respect to (vx, vy, w) of one of its two
// bodies: of b when `second`, of a otherwise.
std::array<std::array<double, 3>, 2> jacobian(const Problem& p, const Contact& c, bool second) {
  const double s = second ? 1.0 : -1.0;
  const double r = p.disks[second ? c.b : c.a].r;
  return {{{s * c.nx, s * c.ny, 0.0}, {s * c.tx, s * c.ty, -r}}};
}

// W and q from the disks and contacts.
void assemble(Problem& p) {
  const int nd = static_cast<int>(p.disks.size()), nc = static_cast<int>(p.contacts.size());
  std::vector<std::vector<std::pair<int, bool>>> touching(nd);  // per disk: (contact, disk is its b)
  for (int k = 0; k < nc; ++k) {
    if (p.contacts[k].a >= 0) touching[p.contacts[k].a].push_back({k, false});
    touching[p.contacts[k].b].push_back({k, true});
  }
  std::vector<Block> parts;
  for (int d = 0; d < nd; ++d) {
    const double inv[3] = {1 / p.disks[d].m, 1 / p.disks[d].m, 1 / p.disks[d].inertia};
    for (const auto& [k, sk] : touching[d])
      for (const auto& [l, sl] : touching[d]) {
        const auto hk = jacobian(p, p.contacts[k], sk), hl = jacobian(p, p.contacts[l], sl);
        double e[2][2] = {{0, 0}, {0, 0}};
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j)
            for (int c = 0; c < 3; ++c) e[i][j] += hk[i][c] * inv[c] * hl[j][c];
        parts.push_back({k, l, e[0][0], e[0][1], e[1][0], e[1][1]});
      }
  }
  std::stable_sort(parts.begin(), parts.end(),
                   [](const Block& x, const Block& y) { return std::make_pair(x.k, x.l) < std::make_pair(y.k, y.l); });
  p.blocks.clear();
  for (const Block& x : parts) {
    if (!p.blocks.empty() && p.blocks.back().k == x.k && p.blocks.back().l == x.l) {
      Block& y = p.blocks.back();
      y.nn += x.nn;
      y.nt += x.nt;
      y.tn += x.tn;
      y.tt += x.tt;
    } else {
      p.blocks.push_back(x);
    }
  }
  p.qn.assign(nc, 0.0);
  p.qt.assign(nc, 0.0);
  for (int k = 0; k < nc; ++k)
    for (bool second : {false, true}) {
      const int d = second ? p.contacts[k].b : p.contacts[k].a;
      if (d < 0) continue;
      const auto h = jacobian(p, p.contacts[k], second);
      const double v[3] = {p.disks[d].vx, p.disks[d].vy, p.disks[d].w};
      for (int c = 0; c < 3; ++c) {
        p.qn[k] += h[0][c] * v[c];
        p.qt[k] += h[1][c] * v[c];
      }
    }
}

// u = W r + q
void contact_velocities(const Problem& p, const std::vector<double>& r, std::vector<double>& un,
                        std::vector<double>& ut) {
  un = p.qn;
  ut = p.qt;
  for (const Block& x : p.blocks) {
    un[x.k] += x.nn * r[2 * x.l] + x.nt * r[2 * x.l + 1];
    ut[x.k] += x.tn * r[2 * x.l] + x.tt * r[2 * x.l + 1];
  }
}

// ------------------------------------------------------------------ file format

void write_problem(const Problem& p, const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) die("cannot write " + path);
  std::fprintf(f, "fc2d_disks v1\nbox_width %.17g gravity %.17g dt %.17g\n", p.width, p.gravity, p.dt);
  std::fprintf(f, "bodies %zu\n", p.disks.size());
  for (std::size_t i = 0; i < p.disks.size(); ++i) {
    const Disk& d = p.disks[i];
    std::fprintf(f, "%zu %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", i, d.x, d.y, d.r, d.m, d.inertia, d.vx,
                 d.vy, d.w);
  }
  std::fprintf(f, "contacts %zu\n", p.contacts.size());
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    const Contact& c = p.contacts[k];
    std::fprintf(f, "%zu %d %d %.17g %.17g %.17g %.17g %.17g\n", k, c.a, c.b, c.nx, c.ny, c.tx, c.ty, c.gap);
  }
  std::fprintf(f, "Wblocks %zu\n", p.blocks.size());
  for (const Block& x : p.blocks)
    std::fprintf(f, "%d %d %.17g %.17g %.17g %.17g\n", x.k, x.l, x.nn, x.nt, x.tn, x.tt);
  std::fprintf(f, "q %zu\n", p.qn.size());
  for (std::size_t k = 0; k < p.qn.size(); ++k) std::fprintf(f, "%zu %.17g %.17g\n", k, p.qn[k], p.qt[k]);
  std::fprintf(f, "end\n");
  if (std::fclose(f) != 0) die("error writing " + path);
}

class Tokens {
 public:
  explicit Tokens(const std::string& path) : path_(path), in_(path) {
    if (!in_) die("cannot open " + path);
  }
  void tag(const char* want) {
    std::string got;
    if (!(in_ >> got) || got != want) die(path_ + ": expected '" + want + "', found '" + got + "'");
  }
  template <class T>
  T get() {
    T v{};
    if (!(in_ >> v)) die(path_ + ": unreadable number");
    return v;
  }
  std::size_t count(const char* name) {
    tag(name);
    return get<std::size_t>();
  }
  void index(std::size_t want) {
    if (get<std::size_t>() != want) die(path_ + ": rows out of order");
  }

 private:
  std::string path_;
  std::ifstream in_;
};

Problem read_problem(const std::string& path) {
  Tokens in(path);
  Problem p;
  in.tag("fc2d_disks");
  in.tag("v1");
  in.tag("box_width");
  p.width = in.get<double>();
  in.tag("gravity");
  p.gravity = in.get<double>();
  in.tag("dt");
  p.dt = in.get<double>();
  p.disks.resize(in.count("bodies"));
  for (std::size_t i = 0; i < p.disks.size(); ++i) {
    in.index(i);
    Disk& d = p.disks[i];
    for (double* v : {&d.x, &d.y, &d.r, &d.m, &d.inertia, &d.vx, &d.vy, &d.w}) *v = in.get<double>();
  }
  p.contacts.resize(in.count("contacts"));
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    in.index(k);
    Contact& c = p.contacts[k];
    c.a = in.get<int>();
    c.b = in.get<int>();
    for (double* v : {&c.nx, &c.ny, &c.tx, &c.ty, &c.gap}) *v = in.get<double>();
    if (c.a < -1 || c.a >= static_cast<int>(p.disks.size()) || c.b < 0 || c.b >= static_cast<int>(p.disks.size()))
      die(path + ": contact " + std::to_string(k) + " names a body that does not exist");
  }
  p.blocks.resize(in.count("Wblocks"));
  for (Block& x : p.blocks) {
    x.k = in.get<int>();
    x.l = in.get<int>();
    for (double* v : {&x.nn, &x.nt, &x.tn, &x.tt}) *v = in.get<double>();
    if (x.k < 0 || x.l < 0 || x.k >= static_cast<int>(p.contacts.size()) || x.l >= static_cast<int>(p.contacts.size()))
      die(path + ": a W block names a contact that does not exist");
  }
  const std::size_t nq = in.count("q");
  if (nq != p.contacts.size()) die(path + ": q needs one row per contact");
  p.qn.resize(nq);
  p.qt.resize(nq);
  for (std::size_t k = 0; k < nq; ++k) {
    in.index(k);
    p.qn[k] = in.get<double>();
    p.qt[k] = in.get<double>();
  }
  in.tag("end");
  return p;
}

// ------------------------------------------------------------------ the pile

// Soft frictionless disks dropped into the box (floor y = 0, walls x = 0 and
// x = width, no lid) and left to come to rest under gravity.
class Pile {
 public:
  static constexpr double kRmin = 0.525, kRmax = 0.875;
  static constexpr double kStiffness = 1e6;    // normal spring, disk-disk and disk-wall
  static constexpr double kDampingRatio = 0.5; // of each contact's dashpot, at its reduced mass
  static constexpr double kDrag = 1.0;         // background drag per unit mass (1/s), stops slow sliding
  static constexpr double kStep = 1e-4;        // about 1/20 of the shortest contact duration
  static constexpr double kSkin = 0.2;         // neighbour-list margin
  static constexpr double kRestSpeed = 1e-5, kMinTime = 2.0, kMaxTime = 60.0;

  Pile(int n, double width, double gravity, std::mt19937_64& rng) : width_(width), g_(gravity) {
    std::uniform_real_distribution<double> radius(kRmin, kRmax), unit(0.0, 1.0);
    disks_.resize(n);
    for (Disk& d : disks_) {
      d = Disk{};
      d.r = radius(rng);
      d.m = 4 * d.r * d.r;
      d.inertia = 0.5 * d.m * d.r * d.r;
    }
    drop_in(unit, rng);
  }

  // Integrates until every disk is slower than kRestSpeed (after kMinTime).
  void settle() {
    fx_.assign(disks_.size(), 0.0);
    fy_.assign(disks_.size(), 0.0);
    build_neighbours();
    forces();
    long steps = 0;
    double vmax = 0;
    for (time_ = 0; time_ < kMaxTime;) {
      // velocity Verlet, the dashpots seeing the half-step velocities
      for (std::size_t i = 0; i < disks_.size(); ++i) {
        Disk& d = disks_[i];
        d.vx += 0.5 * kStep * fx_[i] / d.m;
        d.vy += 0.5 * kStep * fy_[i] / d.m;
        d.x += kStep * d.vx;
        d.y += kStep * d.vy;
      }
      if (moved_too_far()) build_neighbours();
      forces();
      vmax = 0;
      for (std::size_t i = 0; i < disks_.size(); ++i) {
        Disk& d = disks_[i];
        d.vx += 0.5 * kStep * fx_[i] / d.m;
        d.vy += 0.5 * kStep * fy_[i] / d.m;
        vmax = std::max(vmax, std::hypot(d.vx, d.vy));
      }
      time_ += kStep;
      ++steps;
      if (time_ > kMinTime && vmax < kRestSpeed) break;
    }
    double top = 0;
    for (const Disk& d : disks_) top = std::max(top, d.y + d.r);
    std::fprintf(stderr, "pile: %zu disks at rest after t = %.2f (%ld steps, %ld list builds), max speed %.2e, height %.2f\n",
                 disks_.size(), time_, steps, builds_, vmax, top);
    if (vmax >= kRestSpeed) std::fprintf(stderr, "pile: warning: not at rest by t = %g\n", kMaxTime);
  }

  // Disks numbered row by row from the floor up (rows one mean diameter high,
  // left to right in a row); contacts are the pairs (and disk-wall pairs)
  // closer than `gap_below`: disk pairs by (a, b), then walls by disk.
  void to_problem(Problem& p, double gap_below) const {
    p.width = width_;
    p.gravity = g_;
    p.disks = disks_;
    auto row = [](const Disk& d) { return static_cast<long>(std::floor(d.y / (kRmin + kRmax))); };
    std::sort(p.disks.begin(), p.disks.end(),
              [&](const Disk& u, const Disk& v) { return row(u) != row(v) ? row(u) < row(v) : u.x < v.x; });
    p.contacts.clear();
    const auto near = close_pairs(p.disks, gap_below);
    for (const auto& [a, b] : near) {
      const Disk &u = p.disks[a], &v = p.disks[b];
      const double dx = v.x - u.x, dy = v.y - u.y, dist = std::hypot(dx, dy);
      const double nx = dx / dist, ny = dy / dist;
      p.contacts.push_back({a, b, nx, ny, -ny, nx, dist - u.r - v.r});
    }
    for (int i = 0; i < static_cast<int>(p.disks.size()); ++i) {
      const Disk& d = p.disks[i];
      const struct {
        double gap, nx, ny;
      } walls[3] = {{d.y - d.r, 0, 1}, {d.x - d.r, 1, 0}, {width_ - d.x - d.r, -1, 0}};
      for (const auto& wall : walls)
        if (wall.gap < gap_below) p.contacts.push_back({-1, i, wall.nx, wall.ny, -wall.ny, wall.nx, wall.gap});
    }
  }

 private:
  // Random non-overlapping positions, largest disks first, in a column tall
  // enough for a packing fraction of 0.45.
  void drop_in(std::uniform_real_distribution<double>& unit, std::mt19937_64& rng) {
    double area = 0;
    for (const Disk& d : disks_) area += 3.14159265358979323846 * d.r * d.r;
    const double height = area / (0.45 * width_);
    std::vector<int> order(disks_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int i, int j) { return disks_[i].r > disks_[j].r; });
    const double cell = 2 * kRmax;
    const int cx = std::max(1, static_cast<int>(width_ / cell)), cy = std::max(1, static_cast<int>(height / cell));
    std::vector<std::vector<int>> grid(static_cast<std::size_t>(cx) * cy);
    auto cell_of = [&](double x, double y) {
      const int i = std::min(cx - 1, std::max(0, static_cast<int>(x / width_ * cx)));
      const int j = std::min(cy - 1, std::max(0, static_cast<int>(y / height * cy)));
      return std::make_pair(i, j);
    };
    for (int i : order) {
      Disk& d = disks_[i];
      for (long attempt = 0;; ++attempt) {
        if (attempt > 1000000) die("pile: no room left for a disk");
        d.x = d.r + (width_ - 2 * d.r) * unit(rng);
        d.y = d.r + (height - 2 * d.r) * unit(rng);
        const auto [gi, gj] = cell_of(d.x, d.y);
        bool free = true;
        for (int u = std::max(0, gi - 1); free && u <= std::min(cx - 1, gi + 1); ++u)
          for (int v = std::max(0, gj - 1); free && v <= std::min(cy - 1, gj + 1); ++v)
            for (int o : grid[static_cast<std::size_t>(v) * cx + u])
              if (std::hypot(d.x - disks_[o].x, d.y - disks_[o].y) < d.r + disks_[o].r) {
                free = false;
                break;
              }
        if (free) {
          grid[static_cast<std::size_t>(gj) * cx + gi].push_back(i);
          break;
        }
      }
    }
  }

  // All pairs (a < b) of `ds` whose surfaces are closer than `reach`, sorted.
  static std::vector<std::pair<int, int>> close_pairs(const std::vector<Disk>& ds, double reach) {
    double top = 0, right = 0;
    for (const Disk& d : ds) {
      top = std::max(top, d.y);
      right = std::max(right, d.x);
    }
    const double cell = 2 * kRmax + reach;
    const int cx = static_cast<int>(right / cell) + 1, cy = static_cast<int>(std::max(top, 0.0) / cell) + 1;
    std::vector<std::vector<int>> grid(static_cast<std::size_t>(cx) * cy);
    auto col = [&](double x) { return std::min(cx - 1, std::max(0, static_cast<int>(x / cell))); };
    auto row = [&](double y) { return std::min(cy - 1, std::max(0, static_cast<int>(y / cell))); };
    for (int i = 0; i < static_cast<int>(ds.size()); ++i)
      grid[static_cast<std::size_t>(row(ds[i].y)) * cx + col(ds[i].x)].push_back(i);
    std::vector<std::pair<int, int>> out;
    for (int i = 0; i < static_cast<int>(ds.size()); ++i) {
      const int gi = col(ds[i].x), gj = row(ds[i].y);
      for (int u = std::max(0, gi - 1); u <= std::min(cx - 1, gi + 1); ++u)
        for (int v = std::max(0, gj - 1); v <= std::min(cy - 1, gj + 1); ++v)
          for (int j : grid[static_cast<std::size_t>(v) * cx + u])
            if (j > i && std::hypot(ds[j].x - ds[i].x, ds[j].y - ds[i].y) - ds[i].r - ds[j].r < reach)
              out.push_back({i, j});
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  void build_neighbours() {
    neighbours_ = close_pairs(disks_, kSkin);
    anchor_.resize(disks_.size());
    for (std::size_t i = 0; i < disks_.size(); ++i) anchor_[i] = {disks_[i].x, disks_[i].y};
    ++builds_;
  }
  bool moved_too_far() const {
    for (std::size_t i = 0; i < disks_.size(); ++i)
      if (std::hypot(disks_[i].x - anchor_[i].first, disks_[i].y - anchor_[i].second) > 0.5 * kSkin) return true;
    return false;
  }

  // Spring-dashpot repulsion (never attractive), gravity and drag.
  void forces() {
    for (std::size_t i = 0; i < disks_.size(); ++i) {
      const Disk& d = disks_[i];
      fx_[i] = -kDrag * d.m * d.vx;
      fy_[i] = -kDrag * d.m * d.vy - d.m * g_;
      const double c = 2 * kDampingRatio * std::sqrt(kStiffness * d.m);
      auto push = [&](double overlap, double nx, double ny) {  // wall normal (nx, ny) into the box
        if (overlap <= 0) return;
        const double f = std::max(0.0, kStiffness * overlap - c * (d.vx * nx + d.vy * ny));
        fx_[i] += f * nx;
        fy_[i] += f * ny;
      };
      push(d.r - d.y, 0, 1);
      push(d.r - d.x, 1, 0);
      push(d.x + d.r - width_, -1, 0);
    }
    for (const auto& [a, b] : neighbours_) {
      const Disk &u = disks_[a], &v = disks_[b];
      const double dx = v.x - u.x, dy = v.y - u.y, dist = std::hypot(dx, dy);
      const double overlap = u.r + v.r - dist;
      if (overlap <= 0) continue;
      const double nx = dx / dist, ny = dy / dist;
      const double m = u.m * v.m / (u.m + v.m);
      const double closing = (u.vx - v.vx) * nx + (u.vy - v.vy) * ny;
      const double f = std::max(0.0, kStiffness * overlap + 2 * kDampingRatio * std::sqrt(kStiffness * m) * closing);
      fx_[a] -= f * nx;
      fy_[a] -= f * ny;
      fx_[b] += f * nx;
      fy_[b] += f * ny;
    }
  }

  double width_, g_, time_ = 0;
  long builds_ = 0;
  std::vector<Disk> disks_;
  std::vector<double> fx_, fy_;
  std::vector<std::pair<int, int>> neighbours_;
  std::vector<std::pair<double, double>> anchor_;
};

// A settled pile of `n` disks and random free velocities around free fall over
// one step: each of vx, vy, R w drawn from N(0, (kick g dt)^2), then vy -= g dt.
Problem make_pile_problem(int n, unsigned long seed, double kick) {
  std::mt19937_64 rng(seed);
  Pile pile(n, 28.0, 9.81, rng);
  pile.settle();
  Problem p;
  pile.to_problem(p, 1e-2);
  p.dt = 1e-3;
  std::normal_distribution<double> normal(0.0, 1.0);
  const double a = kick * p.gravity * p.dt;
  for (Disk& d : p.disks) {
    d.vx = a * normal(rng);
    d.vy = a * normal(rng) - p.gravity * p.dt;
    d.w = a * normal(rng) / d.r;
  }
  assemble(p);
  return p;
}

// ------------------------------------------------------------------ Siconos

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Siconos takes ownership of everything passed to the problem (matrix, q, mu).
FrictionContactProblem* siconos_problem(const Problem& p, double mu) {
  const int nc = static_cast<int>(p.contacts.size());
  NumericsMatrix* triplets = NM_create(NM_SPARSE, 2 * nc, 2 * nc);
  NM_triplet_alloc(triplets, 4 * static_cast<long>(p.blocks.size()));
  for (const Block& x : p.blocks) {
    const double v[2][2] = {{x.nn, x.nt}, {x.tn, x.tt}};
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        if (v[i][j] != 0.0) NM_entry(triplets, 2 * x.k + i, 2 * x.l + j, v[i][j]);
  }
  SparseBlockStructuredMatrix* sbm = SBM_new();
  if (SBM_from_csparse(2, NM_triplet(triplets), sbm) != 0) die("Siconos could not block the matrix");
  NM_free(triplets);
  auto* q = static_cast<double*>(std::malloc(2 * nc * sizeof(double)));
  auto* mus = static_cast<double*>(std::malloc(nc * sizeof(double)));
  for (int k = 0; k < nc; ++k) {
    q[2 * k] = p.qn[k];
    q[2 * k + 1] = p.qt[k];
    mus[k] = mu;
  }
  return frictionContactProblem_new_with_data(2, nc, NM_new_SBM(2 * nc, 2 * nc, sbm), q, mus);
}

// Independent look at a solution r: the natural-map error written out here
// (it must equal Siconos' fc2d_compute_error), the worst violations of the
// contact law, and u = W r + q against u from the body velocities.
struct Audit {
  double error = 0, min_un = 0, min_rn = 0, cone_excess = 0, body_mismatch = 0;
};

Audit audit(const Problem& p, const std::vector<double>& r, double mu) {
  const int nc = static_cast<int>(p.contacts.size());
  std::vector<double> un, ut;
  contact_velocities(p, r, un, ut);
  // bodies: v = v_free + M^-1 H^T r, then u = H v
  std::vector<std::array<double, 3>> v(p.disks.size());
  for (std::size_t d = 0; d < p.disks.size(); ++d) v[d] = {p.disks[d].vx, p.disks[d].vy, p.disks[d].w};
  for (int k = 0; k < nc; ++k)
    for (bool second : {false, true}) {
      const int d = second ? p.contacts[k].b : p.contacts[k].a;
      if (d < 0) continue;
      const auto h = jacobian(p, p.contacts[k], second);
      const double inv[3] = {1 / p.disks[d].m, 1 / p.disks[d].m, 1 / p.disks[d].inertia};
      for (int c = 0; c < 3; ++c) v[d][c] += inv[c] * (h[0][c] * r[2 * k] + h[1][c] * r[2 * k + 1]);
    }
  Audit out;
  out.min_un = out.min_rn = INFINITY;
  out.cone_excess = -INFINITY;
  double residual2 = 0, r2 = 0, u2 = 0, q2 = 0;
  for (int k = 0; k < nc; ++k) {
    double hv[2] = {0, 0};
    for (bool second : {false, true}) {
      const int d = second ? p.contacts[k].b : p.contacts[k].a;
      if (d < 0) continue;
      const auto h = jacobian(p, p.contacts[k], second);
      for (int c = 0; c < 3; ++c) {
        hv[0] += h[0][c] * v[d][c];
        hv[1] += h[1][c] * v[d][c];
      }
    }
    out.body_mismatch = std::max({out.body_mismatch, std::abs(hv[0] - un[k]), std::abs(hv[1] - ut[k])});
    const double rn = r[2 * k], rt = r[2 * k + 1];
    out.min_un = std::min(out.min_un, un[k]);
    out.min_rn = std::min(out.min_rn, rn);
    out.cone_excess = std::max(out.cone_excess, std::abs(rt) - mu * rn);
    // y = r - (u + mu |u_t| e_n) projected on the cone {|y_t| <= mu y_n}
    double yn = rn - un[k] - mu * std::abs(ut[k]), yt = rt - ut[k];
    if (mu * std::abs(yt) <= -yn) {
      yn = yt = 0;  // polar cone: the apex
    } else if (std::abs(yt) > mu * yn) {
      yn = (yn + mu * std::abs(yt)) / (1 + mu * mu);
      yt = std::copysign(mu * yn, yt);
    }
    residual2 += (rn - yn) * (rn - yn) + (rt - yt) * (rt - yt);
    r2 += rn * rn + rt * rt;
    u2 += un[k] * un[k] + ut[k] * ut[k];
    q2 += p.qn[k] * p.qn[k] + p.qt[k] * p.qt[k];
  }
  const double scale = std::sqrt(std::max({r2, u2, q2}));
  out.error = scale > 0 ? std::sqrt(residual2) / scale : std::sqrt(residual2);
  return out;
}

void write_solution(const Problem& p, const std::vector<double>& r, const std::string& path) {
  std::vector<double> un, ut;
  contact_velocities(p, r, un, ut);
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) die("cannot write " + path);
  std::fprintf(f, "# k rn rt un ut   (Siconos fc2d NSGS; u = W r + q)\n");
  for (std::size_t k = 0; k < un.size(); ++k)
    std::fprintf(f, "%zu %.17g %.17g %.17g %.17g\n", k, r[2 * k], r[2 * k + 1], un[k], ut[k]);
  if (std::fclose(f) != 0) die("error writing " + path);
}

std::vector<double> number_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    out.push_back(std::strtod(item.c_str(), &end));
    if (item.empty() || *end) die("not a number: '" + item + "'");
  }
  return out;
}

std::string fmt(const char* spec, double v) {
  char s[64];
  std::snprintf(s, sizeof s, spec, v);
  return s;
}

void solve(const Problem& p, const std::string& dir, const std::vector<double>& mus, const std::vector<double>& tols,
           int max_iter) {
  const int nc = static_cast<int>(p.contacts.size());
  int opening = 0;
  double q2 = 0;
  for (int k = 0; k < nc; ++k) {
    opening += p.qn[k] > 0;
    q2 += p.qn[k] * p.qn[k] + p.qt[k] * p.qt[k];
  }
  std::printf("# %zu disks, %d contacts (%d with q_n > 0), %zu W blocks, |q| = %.6e\n", p.disks.size(), nc, opening,
              p.blocks.size(), std::sqrt(q2));
  std::printf("# mu tol nc iterations wall_s cpu_s info solver_error error | audit: error min_un min_rn cone_excess "
              "body_mismatch | solution\n");
  for (double mu : mus)
    for (double tol : tols) {
      FrictionContactProblem* fcp = siconos_problem(p, mu);
      SolverOptions* opt = solver_options_create(SICONOS_FRICTION_2D_NSGS);
      opt->iparam[SICONOS_IPARAM_MAX_ITER] = max_iter;
      opt->dparam[SICONOS_DPARAM_TOL] = tol;
      std::vector<double> r(2 * nc, 0.0), u(2 * nc, 0.0);  // cold start
      const double cpu0 = cpu_now();
      const auto wall0 = std::chrono::steady_clock::now();
      const int info = fc2d_driver(fcp, r.data(), u.data(), opt);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      const double cpu = cpu_now() - cpu0;
      double error = 0;
      std::vector<double> w(2 * nc);
      fc2d_compute_error(fcp, r.data(), w.data(), tol, std::sqrt(q2), &error);
      const Audit a = audit(p, r, mu);
      const std::string path = dir + "/mu" + fmt("%g", mu) + "_tol" + fmt("%.0e", tol) + ".txt";
      write_solution(p, r, path);
      std::printf("%g %.0e %d %d %.6g %.6g %d %.4e %.4e | %.4e %.2e %.2e %.2e %.1e | %s\n", mu, tol, nc,
                  opt->iparam[SICONOS_IPARAM_ITER_DONE], wall, cpu, info, opt->dparam[SICONOS_DPARAM_RESIDU], error,
                  a.error, a.min_un, a.min_rn, a.cone_excess, a.body_mismatch, path.c_str());
      std::fflush(stdout);
      solver_options_delete(opt);
      frictionContactProblem_free(fcp);
    }
}

int usage(const char* self) {
  std::fprintf(stderr,
               "usage: %s pile OUT.txt DISKS SEED [KICK]\n"
               "       %s solve PROBLEM.txt SOLUTION_DIR MU_LIST TOL_LIST [MAX_ITER]\n",
               self, self);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    numerics_set_verbose(0);
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "pile" && (argc == 5 || argc == 6)) {
      const int n = std::atoi(argv[3]);
      if (n < 1) die("DISKS must be positive");
      const Problem p = make_pile_problem(n, std::strtoul(argv[4], nullptr, 10), argc == 6 ? std::atof(argv[5]) : 0.5);
      write_problem(p, argv[2]);
      int walls = 0, opening = 0;
      double overlap = 0;
      for (std::size_t k = 0; k < p.contacts.size(); ++k) {
        walls += p.contacts[k].a < 0;
        opening += p.qn[k] > 0;
        overlap = std::max(overlap, -p.contacts[k].gap);
      }
      std::fprintf(stderr, "%s: %d disks, %zu contacts (%d with walls, %d with q_n > 0), %zu W blocks, max overlap %.2e\n",
                   argv[2], n, p.contacts.size(), walls, opening, p.blocks.size(), overlap);
      return 0;
    }
    if (cmd == "solve" && (argc == 6 || argc == 7)) {
      const Problem p = read_problem(argv[2]);
      // The stored W and q must be those of the stored disks and contacts.
      Problem again = p;
      assemble(again);
      if (again.blocks.size() != p.blocks.size()) die("the W blocks do not match the contacts");
      double dw = 0, dq = 0, wmax = 0, qmax = 0;
      for (std::size_t i = 0; i < p.blocks.size(); ++i) {
        const Block &x = p.blocks[i], &y = again.blocks[i];
        if (x.k != y.k || x.l != y.l) die("the W blocks are not sorted by (k, l), or do not match the contacts");
        dw = std::max({dw, std::abs(x.nn - y.nn), std::abs(x.nt - y.nt), std::abs(x.tn - y.tn), std::abs(x.tt - y.tt)});
        wmax = std::max({wmax, std::abs(x.nn), std::abs(x.tt)});
      }
      for (std::size_t k = 0; k < p.qn.size(); ++k) {
        dq = std::max({dq, std::abs(p.qn[k] - again.qn[k]), std::abs(p.qt[k] - again.qt[k])});
        qmax = std::max({qmax, std::abs(p.qn[k]), std::abs(p.qt[k])});
      }
      std::printf("# stored W and q against W and q rebuilt from the disks: max|dW|/max|W| = %.1e, max|dq|/max|q| = %.1e\n",
                  dw / wmax, dq / qmax);
      if (dw > 1e-12 * wmax || dq > 1e-12 * qmax) die("the stored W or q is not that of the disks and contacts");
      solve(p, argv[3], number_list(argv[4]), number_list(argv[5]), argc == 7 ? std::atoi(argv[6]) : 200000);
      return 0;
    }
    return usage(argv[0]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fc2d_siconos: %s\n", e.what());
    return 1;
  }
}
