// peer_fc2d.cpp -- build a 2D frictional contact problem for a dense packing
// of polydisperse disks, save it, and solve it with Siconos numerics fc2d NSGS.
//
//   ./peer_fc2d gen   OUTFILE [N=400] [seed=12345] [vrand_factor=0.5]
//   ./peer_fc2d solve PROBLEMFILE [maxiter_sbm=200000] [maxiter_dense=20000] [soldir=solutions] [both|sbm|dense|extra]
//                     [mus=0.4,0] [tols=1e-4,1e-6,1e-8]
//
// Vendored into cdrheo from ../shared/peers/siconos with two additions (marked
// "cdrheo:"): the lists of mu and tol to solve, and the process CPU seconds of
// each fc2d_driver call (cpu= at the end of the row), for a loaded machine.
//
// File format: see README.md in this folder.
// Build: see build.sh.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <chrono>
#include <ctime>
#include <sstream>
#include <map>
#include <random>
#include <string>
#include <vector>
#include <algorithm>
#include <array>

// fc2d_compute_error.h uses the C99 keyword "restrict", which C++ lacks
#define restrict __restrict
extern "C" {
#include "SiconosConfig.h"
#include "NumericsMatrix.h"
#include "SparseBlockMatrix.h"
#include "FrictionContactProblem.h"
#include "SolverOptions.h"
#include "Friction_cst.h"
#include "fc2d_Solvers.h"
#include "fc2d_compute_error.h"
#include "NonSmoothDrivers.h"
#include "NumericsVerbose.h"
}

struct Body { double x, y, R, m, I, vx, vy, w; };
// contact: i = first body (-1 = fixed wall), j = second body (disk).
// n points from i to j; t = (-ny, nx).  u = (vel. of j's material point) - (vel. of i's).
struct Contact { int i, j; double nx, ny, tx, ty, gap; };
struct Problem {
  double Lx = 0, g = 0, dt = 0;
  std::vector<Body> b;
  std::vector<Contact> c;
  std::map<std::pair<int,int>, std::array<double,4>> W; // (k,l) -> Wnn Wnt Wtn Wtt (row-major)
  std::vector<double> q; // 2*nc: qn qt per contact
};

// ---- H rows of a contact for body 'side' (0: i, 1: j): 2x3 (rows n,t ; cols vx,vy,w)
static void Hblock(const Problem& P, const Contact& c, int side, double h[2][3]) {
  double s = side ? 1.0 : -1.0;
  int bi = side ? c.j : c.i;
  double R = P.b[bi].R;
  h[0][0] = s * c.nx; h[0][1] = s * c.ny; h[0][2] = 0.0;
  h[1][0] = s * c.tx; h[1][1] = s * c.ty; h[1][2] = -R; // both sides: -R_i w_i - R_j w_j
}

static void assemble(Problem& P) {
  int nb = (int)P.b.size(), nc = (int)P.c.size();
  std::vector<std::vector<std::pair<int,int>>> byBody(nb); // (contact, side)
  for (int k = 0; k < nc; ++k) {
    if (P.c[k].i >= 0) byBody[P.c[k].i].push_back({k, 0});
    byBody[P.c[k].j].push_back({k, 1});
  }
  P.W.clear();
  for (int a = 0; a < nb; ++a) {
    const Body& B = P.b[a];
    double minv[3] = {1.0 / B.m, 1.0 / B.m, 1.0 / B.I};
    for (auto& kk : byBody[a]) for (auto& ll : byBody[a]) {
      double hk[2][3], hl[2][3];
      Hblock(P, P.c[kk.first], kk.second, hk);
      Hblock(P, P.c[ll.first], ll.second, hl);
      auto& blk = P.W[{kk.first, ll.first}];
      for (int r = 0; r < 2; ++r) for (int s = 0; s < 2; ++s) {
        double v = 0; for (int d = 0; d < 3; ++d) v += hk[r][d] * minv[d] * hl[s][d];
        blk[2 * r + s] += v;
      }
    }
  }
  P.q.assign(2 * nc, 0.0);
  for (int k = 0; k < nc; ++k) {
    for (int side = 0; side < 2; ++side) {
      int bi = side ? P.c[k].j : P.c[k].i; if (bi < 0) continue;
      double h[2][3]; Hblock(P, P.c[k], side, h);
      double V[3] = {P.b[bi].vx, P.b[bi].vy, P.b[bi].w};
      for (int r = 0; r < 2; ++r) for (int d = 0; d < 3; ++d) P.q[2 * k + r] += h[r][d] * V[d];
    }
  }
}

// ---------------- packing generation (soft-disk damped MD under gravity) -------------
static void generate(Problem& P, int N, unsigned seed, double vfac) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::normal_distribution<double> G(0.0, 1.0);
  const double Rmin = 0.525, Rmax = 0.875;
  P.Lx = 28.0; P.g = 9.81; P.dt = 1e-3;
  P.b.resize(N);
  int perRow = (int)std::floor(P.Lx / (2 * Rmax + 0.1));
  double sp = P.Lx / perRow;
  for (int a = 0; a < N; ++a) {
    Body& B = P.b[a];
    B.R = Rmin + (Rmax - Rmin) * U(rng);
    B.m = 4.0 * B.R * B.R;
    B.I = 0.5 * B.m * B.R * B.R;
    int row = a / perRow, col = a % perRow;
    B.x = (col + 0.5) * sp + 0.04 * (U(rng) - 0.5);
    B.y = Rmax + 0.1 + row * sp;
    B.vx = 0.3 * G(rng); B.vy = 0.3 * G(rng); B.w = 0;
  }
  // damped MD, frictionless, translations only
  const double kn = 1e6, zeta = 0.7, gam = 2.0;
  const double h = 1e-4; // MD step
  std::vector<double> fx(N), fy(N);
  const double cs = 2 * Rmax + 1e-3;
  int ncx = std::max(1, (int)std::floor(P.Lx / cs));
  double t = 0; int step = 0;
  for (;; ++step) {
    double ymax = 0; for (auto& B : P.b) ymax = std::max(ymax, B.y);
    int ncy = std::max(1, (int)std::floor((ymax + Rmax) / cs) + 1);
    std::vector<std::vector<int>> cell(ncx * ncy);
    auto cidx = [&](double x, double y, int& cx, int& cy) {
      cx = std::min(ncx - 1, std::max(0, (int)std::floor(x / (P.Lx / ncx))));
      cy = std::min(ncy - 1, std::max(0, (int)std::floor(y / cs)));
    };
    for (int a = 0; a < N; ++a) { int cx, cy; cidx(P.b[a].x, P.b[a].y, cx, cy); cell[cy * ncx + cx].push_back(a); }
    for (int a = 0; a < N; ++a) { fx[a] = -gam * P.b[a].m * P.b[a].vx; fy[a] = -P.b[a].m * P.g - gam * P.b[a].m * P.b[a].vy; }
    for (int a = 0; a < N; ++a) {
      int cx, cy; cidx(P.b[a].x, P.b[a].y, cx, cy);
      for (int dy = -1; dy <= 1; ++dy) for (int dx = -1; dx <= 1; ++dx) {
        int X = cx + dx, Y = cy + dy; if (X < 0 || Y < 0 || X >= ncx || Y >= ncy) continue;
        for (int bI : cell[Y * ncx + X]) {
          if (bI <= a) continue;
          double rx = P.b[bI].x - P.b[a].x, ry = P.b[bI].y - P.b[a].y;
          double d = std::sqrt(rx * rx + ry * ry), delta = P.b[a].R + P.b[bI].R - d;
          if (delta <= 0) continue;
          double nx = rx / d, ny = ry / d;
          double meff = P.b[a].m * P.b[bI].m / (P.b[a].m + P.b[bI].m);
          double vn = (P.b[bI].vx - P.b[a].vx) * nx + (P.b[bI].vy - P.b[a].vy) * ny;
          double F = kn * delta - 2 * zeta * std::sqrt(kn * meff) * vn; if (F < 0) F = 0;
          fx[bI] += F * nx; fy[bI] += F * ny; fx[a] -= F * nx; fy[a] -= F * ny;
        }
      }
    }
    for (int a = 0; a < N; ++a) { // walls
      Body& B = P.b[a];
      double c = 2 * zeta * std::sqrt(kn * B.m);
      double d;
      if ((d = B.R - B.y) > 0) { double F = kn * d - c * B.vy; if (F > 0) fy[a] += F; }
      if ((d = B.R - B.x) > 0) { double F = kn * d - c * B.vx; if (F > 0) fx[a] += F; }
      if ((d = B.x + B.R - P.Lx) > 0) { double F = kn * d + c * B.vx; if (F > 0) fx[a] -= F; }
    }
    double vmax = 0;
    for (int a = 0; a < N; ++a) {
      Body& B = P.b[a];
      B.vx += h * fx[a] / B.m; B.vy += h * fy[a] / B.m;
      B.x += h * B.vx; B.y += h * B.vy;
      vmax = std::max(vmax, std::hypot(B.vx, B.vy));
    }
    t += h;
    if ((t > 5.0 && vmax < 1e-5) || t > 60.0) {
      fprintf(stderr, "packing: MD stopped at t=%.3f (steps=%d), vmax=%.3e\n", t, step + 1, vmax);
      break;
    }
  }
  // contacts: gap < gap_tol
  const double gap_tol = 1e-2;
  P.c.clear();
  for (int a = 0; a < N; ++a) for (int bI = a + 1; bI < N; ++bI) {
    double rx = P.b[bI].x - P.b[a].x, ry = P.b[bI].y - P.b[a].y;
    double d = std::sqrt(rx * rx + ry * ry), gap = d - P.b[a].R - P.b[bI].R;
    if (gap < gap_tol) { double nx = rx / d, ny = ry / d; P.c.push_back({a, bI, nx, ny, -ny, nx, gap}); }
  }
  for (int a = 0; a < N; ++a) {
    const Body& B = P.b[a]; double gap;
    if ((gap = B.y - B.R) < gap_tol) P.c.push_back({-1, a, 0, 1, -1, 0, gap});          // floor
    if ((gap = B.x - B.R) < gap_tol) P.c.push_back({-1, a, 1, 0, 0, 1, gap});           // left wall
    if ((gap = P.Lx - B.x - B.R) < gap_tol) P.c.push_back({-1, a, -1, 0, 0, -1, gap});  // right wall
  }
  // free velocities: random field + gravity*dt
  double a0 = vfac * P.g * P.dt;
  for (auto& B : P.b) {
    B.vx = a0 * G(rng); B.vy = a0 * G(rng) - P.g * P.dt; B.w = a0 / B.R * G(rng);
  }
}

// ---------------- file I/O ----------------
static void writeProblem(const Problem& P, const char* fn) {
  FILE* f = fopen(fn, "w"); if (!f) { perror(fn); exit(1); }
  fprintf(f, "fc2d_disks v1\n");
  fprintf(f, "box_width %.17g gravity %.17g dt %.17g\n", P.Lx, P.g, P.dt);
  fprintf(f, "bodies %zu\n", P.b.size());
  for (size_t a = 0; a < P.b.size(); ++a) {
    const Body& B = P.b[a];
    fprintf(f, "%zu %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", a, B.x, B.y, B.R, B.m, B.I, B.vx, B.vy, B.w);
  }
  fprintf(f, "contacts %zu\n", P.c.size());
  for (size_t k = 0; k < P.c.size(); ++k) {
    const Contact& c = P.c[k];
    fprintf(f, "%zu %d %d %.17g %.17g %.17g %.17g %.17g\n", k, c.i, c.j, c.nx, c.ny, c.tx, c.ty, c.gap);
  }
  fprintf(f, "Wblocks %zu\n", P.W.size());
  for (auto& e : P.W)
    fprintf(f, "%d %d %.17g %.17g %.17g %.17g\n", e.first.first, e.first.second, e.second[0], e.second[1], e.second[2], e.second[3]);
  fprintf(f, "q %zu\n", P.c.size());
  for (size_t k = 0; k < P.c.size(); ++k) fprintf(f, "%zu %.17g %.17g\n", k, P.q[2 * k], P.q[2 * k + 1]);
  fprintf(f, "end\n");
  fclose(f);
}

static void readProblem(Problem& P, const char* fn) {
  FILE* f = fopen(fn, "r"); if (!f) { perror(fn); exit(1); }
  char tag[64]; size_t n; int rc = 0;
  auto chk = [&](bool ok) { if (!ok) { fprintf(stderr, "parse error in %s\n", fn); exit(1); } };
  chk(fscanf(f, "%63s v1", tag) == 1 && !strcmp(tag, "fc2d_disks"));
  chk(fscanf(f, " box_width %lf gravity %lf dt %lf", &P.Lx, &P.g, &P.dt) == 3);
  chk(fscanf(f, " bodies %zu", &n) == 1); P.b.resize(n);
  for (size_t a = 0; a < n; ++a) { size_t id; Body& B = P.b[a];
    chk(fscanf(f, "%zu %lf %lf %lf %lf %lf %lf %lf %lf", &id, &B.x, &B.y, &B.R, &B.m, &B.I, &B.vx, &B.vy, &B.w) == 9 && id == a); }
  chk(fscanf(f, " contacts %zu", &n) == 1); P.c.resize(n);
  for (size_t k = 0; k < n; ++k) { size_t id; Contact& c = P.c[k];
    chk(fscanf(f, "%zu %d %d %lf %lf %lf %lf %lf", &id, &c.i, &c.j, &c.nx, &c.ny, &c.tx, &c.ty, &c.gap) == 8 && id == k); }
  chk(fscanf(f, " Wblocks %zu", &n) == 1);
  for (size_t e = 0; e < n; ++e) { int k, l; std::array<double,4> v;
    chk(fscanf(f, "%d %d %lf %lf %lf %lf", &k, &l, &v[0], &v[1], &v[2], &v[3]) == 6); P.W[{k, l}] = v; }
  chk(fscanf(f, " q %zu", &n) == 1 && n == P.c.size()); P.q.resize(2 * n);
  for (size_t k = 0; k < n; ++k) { size_t id; chk(fscanf(f, "%zu %lf %lf", &id, &P.q[2 * k], &P.q[2 * k + 1]) == 3 && id == k); }
  chk(fscanf(f, " %63s", tag) == 1 && !strcmp(tag, "end"));
  (void)rc;
  fclose(f);
}

// ---------------- Siconos problem construction ----------------
static NumericsMatrix* makeSBM(const Problem& P) {
  int n = 2 * (int)P.c.size();
  NumericsMatrix* T = NM_create(NM_SPARSE, n, n);
  NM_triplet_alloc(T, 4 * P.W.size());
  for (auto& e : P.W) {
    int k = e.first.first, l = e.first.second;
    for (int r = 0; r < 2; ++r) for (int s = 0; s < 2; ++s)
      if (e.second[2 * r + s] != 0.0) NM_entry(T, 2 * k + r, 2 * l + s, e.second[2 * r + s]);
  }
  SparseBlockStructuredMatrix* sbm = SBM_new();
  if (SBM_from_csparse(2, NM_triplet(T), sbm)) { fprintf(stderr, "SBM_from_csparse failed\n"); exit(1); }
  NM_free(T);
  return NM_new_SBM(n, n, sbm);
}
static NumericsMatrix* makeDense(const Problem& P) {
  int n = 2 * (int)P.c.size();
  double* A = (double*)calloc((size_t)n * n, sizeof(double));
  for (auto& e : P.W) {
    int k = e.first.first, l = e.first.second;
    for (int r = 0; r < 2; ++r) for (int s = 0; s < 2; ++s)
      A[(2 * k + r) + (size_t)(2 * l + s) * n] = e.second[2 * r + s]; // column-major
  }
  return NM_create_from_data(NM_DENSE, n, n, A);
}
static FrictionContactProblem* makeFCP(const Problem& P, NumericsMatrix* M, double mu) {
  int nc = (int)P.c.size();
  double* q = (double*)malloc(2 * nc * sizeof(double));
  double* m = (double*)malloc(nc * sizeof(double));
  for (int i = 0; i < 2 * nc; ++i) q[i] = P.q[i];
  for (int i = 0; i < nc; ++i) m[i] = mu;
  return frictionContactProblem_new_with_data(2, nc, M, q, m);
}

// ---------------- independent checks ----------------
struct Check { double minUn, maxActUn, minRn, maxConeViol, maxCompl, maxStickUt, maxSlipDir, bodyConsist, natmap; int nAct, nStick, nSlip, nOpen; };
static Check check(const Problem& P, const std::vector<double>& r, double mu) {
  int nc = (int)P.c.size(), nb = (int)P.b.size();
  // u = W r + q from blocks
  std::vector<double> u(P.q);
  for (auto& e : P.W) {
    int k = e.first.first, l = e.first.second;
    u[2 * k] += e.second[0] * r[2 * l] + e.second[1] * r[2 * l + 1];
    u[2 * k + 1] += e.second[2] * r[2 * l] + e.second[3] * r[2 * l + 1];
  }
  // body level: V = Vfree + M^-1 H^T r ; u2 = H V
  std::vector<double> V(3 * nb);
  for (int a = 0; a < nb; ++a) { V[3 * a] = P.b[a].vx; V[3 * a + 1] = P.b[a].vy; V[3 * a + 2] = P.b[a].w; }
  for (int k = 0; k < nc; ++k) for (int side = 0; side < 2; ++side) {
    int bi = side ? P.c[k].j : P.c[k].i; if (bi < 0) continue;
    double h[2][3]; Hblock(P, P.c[k], side, h);
    double minv[3] = {1 / P.b[bi].m, 1 / P.b[bi].m, 1 / P.b[bi].I};
    for (int d = 0; d < 3; ++d) V[3 * bi + d] += minv[d] * (h[0][d] * r[2 * k] + h[1][d] * r[2 * k + 1]);
  }
  Check C{1e300, 0, 1e300, -1e300, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  double rmax = 0, umax = 0;
  for (int k = 0; k < nc; ++k) { rmax = std::max(rmax, std::fabs(r[2 * k])); umax = std::max(umax, std::fabs(u[2 * k]) + std::fabs(u[2 * k + 1])); }
  double nat = 0, nr = 0, nu = 0, nq = 0;
  for (int k = 0; k < nc; ++k) {
    double rn = r[2 * k], rt = r[2 * k + 1], un = u[2 * k], ut = u[2 * k + 1];
    double u2[2] = {0, 0};
    for (int side = 0; side < 2; ++side) {
      int bi = side ? P.c[k].j : P.c[k].i; if (bi < 0) continue;
      double h[2][3]; Hblock(P, P.c[k], side, h);
      for (int rr = 0; rr < 2; ++rr) for (int d = 0; d < 3; ++d) u2[rr] += h[rr][d] * V[3 * bi + d];
    }
    C.bodyConsist = std::max(C.bodyConsist, std::max(std::fabs(u2[0] - un), std::fabs(u2[1] - ut)));
    C.minUn = std::min(C.minUn, un); C.minRn = std::min(C.minRn, rn);
    C.maxConeViol = std::max(C.maxConeViol, std::fabs(rt) - mu * rn);
    C.maxCompl = std::max(C.maxCompl, std::fabs(rn * un));
    if (rn > 1e-12 * rmax) {
      C.nAct++; C.maxActUn = std::max(C.maxActUn, std::fabs(un));
      if (std::fabs(rt) < mu * rn * (1 - 1e-6)) { C.nStick++; C.maxStickUt = std::max(C.maxStickUt, std::fabs(ut)); }
      else { C.nSlip++; C.maxSlipDir = std::max(C.maxSlipDir, rt * ut); } // must be <= 0
    } else C.nOpen++;
    // natural map (De Saxce, rho=1), same as Siconos fc2d_unitary_compute_and_add_error
    double w0 = rn - un - mu * std::fabs(ut), w1 = rt - ut;
    double nt = std::fabs(w1);
    if (mu * nt <= -w0) { w0 = 0; w1 = 0; }
    else if (nt > mu * w0) { w0 = (mu * nt + w0) / (mu * mu + 1); w1 = mu * w0 * (w1 > 0 ? 1 : (w1 < 0 ? -1 : 0)); }
    nat += (rn - w0) * (rn - w0) + (rt - w1) * (rt - w1);
    nr += rn * rn + rt * rt; nu += un * un + ut * ut; nq += P.q[2 * k] * P.q[2 * k] + P.q[2 * k + 1] * P.q[2 * k + 1];
  }
  C.natmap = std::sqrt(nat) / std::max(std::sqrt(nr), std::max(std::sqrt(nu), std::sqrt(nq)));
  (void)umax;
  return C;
}

static void writeSolution(const char* fn, const Problem& P, const std::vector<double>& r) {
  FILE* f = fopen(fn, "w"); if (!f) { perror(fn); return; }
  int nc = (int)P.c.size();
  std::vector<double> u(P.q);
  for (auto& e : P.W) {
    int k = e.first.first, l = e.first.second;
    u[2 * k] += e.second[0] * r[2 * l] + e.second[1] * r[2 * l + 1];
    u[2 * k + 1] += e.second[2] * r[2 * l] + e.second[3] * r[2 * l + 1];
  }
  fprintf(f, "# k rn rt un ut   (u = W r + q)\n");
  for (int k = 0; k < nc; ++k) fprintf(f, "%d %.17g %.17g %.17g %.17g\n", k, r[2 * k], r[2 * k + 1], u[2 * k], u[2 * k + 1]);
  fclose(f);
}

// cdrheo: comma-separated list of reals
static std::vector<double> parseList(const std::string& s) {
  std::vector<double> v; std::stringstream ss(s); std::string item;
  while (std::getline(ss, item, ',')) v.push_back(atof(item.c_str()));
  return v;
}
static double cpuSeconds() {
  timespec ts; clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts); return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void solveAll(const Problem& P, int maxSbm, int maxDense, const std::string& soldir, const std::string& which,
                     const std::vector<double>& mus, const std::vector<double>& tols) {
  int nc = (int)P.c.size(), n = 2 * nc;
  double nq = 0; for (double v : P.q) nq += v * v; nq = std::sqrt(nq);
  int nOpenQ = 0; for (int k = 0; k < nc; ++k) if (P.q[2 * k] > 0) nOpenQ++;
  printf("# bodies=%zu contacts=%d Wblocks=%zu ||q||=%.6e contacts_with_qn>0=%d\n", P.b.size(), nc, P.W.size(), nq, nOpenQ);
  printf("%-6s %-4s %-7s %5s %8s %10s %5s %12s %12s %10s %10s %10s %10s %10s %10s  %s\n",
         "store", "mu", "tol", "nc", "iters", "seconds", "info", "siconos_err", "full_err", "min_un", "max|un|act", "min_rn",
         "cone_viol", "stick|ut|", "slip_rt*ut", "act/stick/slip/open");
  for (int storage = 0; storage < 2; ++storage) {
    if ((storage == 0 && which == "dense") || (storage == 1 && which == "sbm")) continue;
    for (double mu : mus) for (double tol : tols) {
      NumericsMatrix* M = storage == 0 ? makeSBM(P) : makeDense(P);
      FrictionContactProblem* fcp = makeFCP(P, M, mu);
      SolverOptions* opt = solver_options_create(SICONOS_FRICTION_2D_NSGS);
      opt->iparam[SICONOS_IPARAM_MAX_ITER] = storage == 0 ? maxSbm : maxDense;
      opt->dparam[SICONOS_DPARAM_TOL] = tol;
      std::vector<double> r(n, 0.0), u(n, 0.0);
      double c0 = cpuSeconds();
      auto t0 = std::chrono::steady_clock::now();
      int info = fc2d_driver(fcp, r.data(), u.data(), opt);
      auto t1 = std::chrono::steady_clock::now();
      double cpu = cpuSeconds() - c0;
      double secs = std::chrono::duration<double>(t1 - t0).count();
      int iters = opt->iparam[SICONOS_IPARAM_ITER_DONE];
      double serr = opt->dparam[SICONOS_DPARAM_RESIDU];
      std::vector<double> w(n);
      double ferr = 0;
      fc2d_compute_error(fcp, r.data(), w.data(), tol, nq, &ferr);
      Check C = check(P, r, mu);
      printf("%-6s %-4.1f %-7.0e %5d %8d %10.4f %5d %12.4e %12.4e %10.2e %10.2e %10.2e %10.2e %10.2e %10.2e  %d/%d/%d/%d  nat=%.3e body=%.1e cpu=%.4f\n",
             storage == 0 ? "sbm" : "dense", mu, tol, nc, iters, secs, info, serr, ferr, C.minUn, C.maxActUn, C.minRn,
             C.maxConeViol, C.maxStickUt, C.maxSlipDir, C.nAct, C.nStick, C.nSlip, C.nOpen, C.natmap, C.bodyConsist, cpu);
      fflush(stdout);
      char fn[512];
      snprintf(fn, sizeof fn, "%s/sol_%s_mu%.1f_tol%.0e.txt", soldir.c_str(), storage == 0 ? "sbm" : "dense", mu, tol);
      writeSolution(fn, P, r);
      if (storage == 0 && tol == 1e-4) { // Siconos own .dat dump (SBM storage) for this mu
        snprintf(fn, sizeof fn, "%s/siconos_fc2d_mu%.1f.dat", soldir.c_str(), mu);
        frictionContact_printInFilename(fcp, fn);
      }
      solver_options_delete(opt);
      frictionContactProblem_free(fcp);
    }
  }
}

// other fc2d solvers of the driver (dense storage): CPG and LEMKE, mu = 0.4 and 0
static void solveExtra(const Problem& P, const std::string& soldir) {
  int nc = (int)P.c.size(), n = 2 * nc;
  double nq = 0; for (double v : P.q) nq += v * v; nq = std::sqrt(nq);
  const int ids[2] = {SICONOS_FRICTION_2D_CPG, SICONOS_FRICTION_2D_LEMKE};
  for (int id : ids) for (double mu : {0.4, 0.0}) {
    NumericsMatrix* M = makeDense(P);
    FrictionContactProblem* fcp = makeFCP(P, M, mu);
    SolverOptions* opt = solver_options_create(id);
    if (id == SICONOS_FRICTION_2D_CPG) { opt->iparam[SICONOS_IPARAM_MAX_ITER] = 100000; opt->dparam[SICONOS_DPARAM_TOL] = 1e-8; }
    std::vector<double> r(n, 0.0), u(n, 0.0);
    auto t0 = std::chrono::steady_clock::now();
    int info = fc2d_driver(fcp, r.data(), u.data(), opt);
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<double> w(n); double ferr = 0;
    fc2d_compute_error(fcp, r.data(), w.data(), 1e-8, nq, &ferr);
    Check C = check(P, r, mu);
    printf("%-6s mu=%.1f iparam0=%d dparam0=%.1e nc=%d iters=%d secs=%.3f info=%d dparam1=%.4e full_err=%.4e min_un=%.2e min_rn=%.2e cone_viol=%.2e act/stick/slip/open=%d/%d/%d/%d\n",
           solver_options_id_to_name(id), mu, opt->iparam[0], opt->dparam[0], nc, opt->iparam[SICONOS_IPARAM_ITER_DONE], secs, info,
           opt->dparam[SICONOS_DPARAM_RESIDU], ferr, C.minUn, C.minRn, C.maxConeViol, C.nAct, C.nStick, C.nSlip, C.nOpen);
    fflush(stdout);
    char fn[512];
    snprintf(fn, sizeof fn, "%s/sol_%s_mu%.1f.txt", soldir.c_str(), solver_options_id_to_name(id), mu);
    writeSolution(fn, P, r);
    solver_options_delete(opt);
    frictionContactProblem_free(fcp);
  }
}

int main(int argc, char** argv) {
  numerics_set_verbose(0);
  if (argc >= 3 && !strcmp(argv[1], "gen")) {
    int N = argc > 3 ? atoi(argv[3]) : 400;
    unsigned seed = argc > 4 ? (unsigned)atoi(argv[4]) : 12345u;
    double vfac = argc > 5 ? atof(argv[5]) : 0.5;
    Problem P; generate(P, N, seed, vfac); assemble(P);
    writeProblem(P, argv[2]);
    int nw = 0; double gmin = 1e9, gmax = -1e9;
    for (auto& c : P.c) { if (c.i < 0) nw++; gmin = std::min(gmin, c.gap); gmax = std::max(gmax, c.gap); }
    double ymax = 0; for (auto& B : P.b) ymax = std::max(ymax, B.y + B.R);
    fprintf(stderr, "wrote %s: bodies=%d contacts=%zu (walls %d) Wblocks=%zu gap in [%.3e, %.3e] height=%.2f\n",
            argv[2], N, P.c.size(), nw, P.W.size(), gmin, gmax, ymax);
    return 0;
  }
  if (argc >= 3 && !strcmp(argv[1], "solve")) {
    Problem P; readProblem(P, argv[2]);
    // sanity: re-assemble W, q from bodies/contacts and compare with the stored ones
    Problem Q = P; assemble(Q);
    double dW = 0, dq = 0;
    if (Q.W.size() != P.W.size()) { fprintf(stderr, "W structure mismatch\n"); return 1; }
    for (auto& e : P.W) { auto& o = Q.W.at(e.first); for (int i = 0; i < 4; ++i) dW = std::max(dW, std::fabs(o[i] - e.second[i])); }
    for (size_t i = 0; i < P.q.size(); ++i) dq = std::max(dq, std::fabs(P.q[i] - Q.q[i]));
    printf("# re-assembly check: max|dW|=%.2e max|dq|=%.2e\n", dW, dq);
    int maxSbm = argc > 3 ? atoi(argv[3]) : 200000;
    int maxDense = argc > 4 ? atoi(argv[4]) : 20000;
    std::string soldir = argc > 5 ? argv[5] : "solutions";
    std::string which = argc > 6 ? argv[6] : "both";
    std::vector<double> mus = parseList(argc > 7 ? argv[7] : "0.4,0");
    std::vector<double> tols = parseList(argc > 8 ? argv[8] : "1e-4,1e-6,1e-8");
    if (which == "extra") solveExtra(P, soldir); else solveAll(P, maxSbm, maxDense, soldir, which, mus, tols);
    return 0;
  }
  fprintf(stderr, "usage: %s gen OUT [N seed vfac] | solve FILE [maxiter_sbm maxiter_dense soldir]\n", argv[0]);
  return 2;
}
