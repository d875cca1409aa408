#include "measure/profiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "base/error.hpp"

namespace cdrheo::measure {

double disk_area_below(double yc, double r, double y) {
  const double t = std::clamp((y - yc) / r, -1.0, 1.0);
  return r * r * (t * std::sqrt(1.0 - t * t) + std::asin(t) + 0.5 * std::numbers::pi);
}

double disk_area_between(double yc, double r, double y0, double y1) {
  if (y1 <= yc - r || y0 >= yc + r || y1 <= y0) return 0.0;
  if (y0 <= yc - r && y1 >= yc + r) return std::numbers::pi * r * r;
  return disk_area_below(yc, r, y1) - disk_area_below(yc, r, y0);
}

int SlabGrid::slab_of(double y) const {
  const double s = std::floor((y - y0) / h);
  if (s < 0) return -1;
  if (s >= n) return n;
  return static_cast<int>(s);
}

SlabSums& SlabSums::operator+=(const SlabSums& o) {
  area += o.area;
  c += o.c;
  cd += o.cd;
  cdd += o.cdd;
  for (int k = 0; k < 3; ++k) {
    q[k] += o.q[k];
    qd[k] += o.qd[k];
    qq[k] += o.qq[k];
    mvv[k] += o.mvv[k];
  }
  m += o.m;
  md += o.md;
  mdd += o.mdd;
  for (int k = 0; k < 2; ++k) {
    mv[k] += o.mv[k];
    mvd[k] += o.mvd[k];
  }
  for (int k = 0; k < 4; ++k) con[k] += o.con[k];
  weight += o.weight;
  return *this;
}

ProfileSums::ProfileSums(const SlabGrid& g, double Lx_) : grid(g), Lx(Lx_), slab(static_cast<std::size_t>(g.n)) {
  if (!(g.h > 0) || g.n < 1) throw Error("slab grid needs a positive slab height and at least one slab");
}

ProfileSums& ProfileSums::operator+=(const ProfileSums& o) {
  if (o.slab.size() != slab.size() || o.grid.h != grid.h || o.grid.y0 != grid.y0)
    throw Error("adding profile sums over different slab grids");
  samples += o.samples;
  for (std::size_t s = 0; s < slab.size(); ++s) slab[s] += o.slab[s];
  return *this;
}

void ProfileSums::clear() {
  samples = 0;
  std::fill(slab.begin(), slab.end(), SlabSums{});
}

void accumulate_profiles(ProfileSums& S, const Grains& g, const ContactSet& c, double dt, bool rotation) {
  const SlabGrid& G = S.grid;
  const int n = G.n;
  const double top = G.y0 + n * G.h;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double y = g.y[k], r = g.r[k];
    // Area: every slab the disk touches.
    const int s0 = std::max(0, G.slab_of(y - r)), s1 = std::min(n - 1, G.slab_of(y + r));
    for (int s = s0; s <= s1; ++s) S.slab[s].area += disk_area_between(y, r, G.y0 + s * G.h, G.y0 + (s + 1) * G.h);
    if (g.inv_m[k] == 0.0) continue;
    // Weight above planes, averaged over each slab: 1 for slabs below the
    // centre, the fraction of the slab below it for the slab holding it.
    const int sc = G.slab_of(y);
    for (int s = 0; s < std::min(sc, n); ++s) S.slab[s].weight += g.m[k];
    if (sc >= 0 && sc < n) {
      SlabSums& b = S.slab[sc];
      b.weight += g.m[k] * (y - (G.y0 + sc * G.h)) / G.h;
      const double d = y - G.centre(sc);
      const double q[3] = {g.vx[k], g.vy[k], rotation ? r * g.w[k] : 0.0};
      b.c += 1;
      b.cd += d;
      b.cdd += d * d;
      for (int a = 0; a < 3; ++a) {
        b.q[a] += q[a];
        b.qd[a] += q[a] * d;
        b.qq[a] += q[a] * q[a];
      }
      const double m = g.m[k];
      b.m += m;
      b.md += m * d;
      b.mdd += m * d * d;
      b.mv[0] += m * q[0];
      b.mv[1] += m * q[1];
      b.mvd[0] += m * q[0] * d;
      b.mvd[1] += m * q[1] * d;
      b.mvv[0] += m * q[0] * q[0];
      b.mvv[1] += m * q[0] * q[1];
      b.mvv[2] += m * q[1] * q[1];
    }
  }
  // Contacts: l (x) P / dt shared by the length of the branch vector inside
  // each slab.
  const double inv_dt = 1.0 / dt;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double pn = c.pn[k], pt = rotation ? c.pt[k] : 0.0;
    if (pn == 0.0 && pt == 0.0) continue;
    const double nx = c.nx[k], ny = c.ny[k];
    const double px = (pn * nx - pt * ny) * inv_dt, py = (pn * ny + pt * nx) * inv_dt;
    const double lx = c.dist[k] * nx, ly = c.dist[k] * ny;
    const double t[4] = {lx * px, lx * py, ly * px, ly * py};
    const double ya = g.y[c.i[k]], yb = ya + c.dy[k];
    const double lo = std::min(ya, yb), hi = std::max(ya, yb);
    if (hi <= G.y0 || lo >= top) continue;
    if (hi - lo < 1e-12 * c.dist[k]) {  // horizontal: whole to the slab holding it
      const int s = G.slab_of(lo);
      if (s >= 0 && s < n)
        for (int a = 0; a < 4; ++a) S.slab[s].con[a] += t[a];
      continue;
    }
    const double inv_len = 1.0 / (hi - lo);
    const int s0 = std::max(0, G.slab_of(lo)), s1 = std::min(n - 1, G.slab_of(hi));
    for (int s = s0; s <= s1; ++s) {
      const double a0 = std::max(lo, G.y0 + s * G.h), a1 = std::min(hi, G.y0 + (s + 1) * G.h);
      if (a1 <= a0) continue;
      const double share = (a1 - a0) * inv_len;
      for (int a = 0; a < 4; ++a) S.slab[s].con[a] += share * t[a];
    }
  }
  ++S.samples;
}

Profiles compute_profiles(const ProfileSums& S) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int n = S.grid.n;
  Profiles P;
  auto resize = [&](std::vector<double>& v) { v.assign(static_cast<std::size_t>(n), nan); };
  for (auto* v : {&P.y, &P.nu, &P.count, &P.ux, &P.T, &P.gd, &P.sxx, &P.sxy, &P.syx, &P.syy, &P.sxx_kin, &P.syy_kin,
                  &P.sxy_kin, &P.p, &P.sigma, &P.N1, &P.M})
    resize(*v);
  if (S.samples == 0) return P;
  const double ns = static_cast<double>(S.samples);
  const double A = S.Lx * S.grid.h * ns;  // slab area times samples
  for (int s = 0; s < n; ++s) {
    const SlabSums& b = S.slab[s];
    P.y[s] = S.grid.centre(s);
    P.nu[s] = b.area / A;
    P.count[s] = b.c / ns;
    P.M[s] = b.weight / (S.Lx * ns);
    double kin[3] = {0, 0, 0};  // xx, xy, yy
    if (b.c >= 2) {
      const double mean_d = b.cd / b.c;
      const double Sdd = b.cdd - b.cd * mean_d;
      const bool fit = Sdd > 1e-12 * b.c * S.grid.h * S.grid.h;
      double var[3];
      for (int a = 0; a < 3; ++a) {
        const double Sq = b.q[a];
        const double Sqd = b.qd[a] - Sq * mean_d;
        const double Sqq = b.qq[a] - Sq * Sq / b.c;
        const double slope = fit ? Sqd / Sdd : 0.0;
        var[a] = std::max(0.0, (Sqq - (fit ? Sqd * slope : 0.0)) / b.c);
        if (a == 0) P.ux[s] = Sq / b.c - slope * mean_d;
      }
      P.T[s] = var[0] + var[1] + 0.5 * var[2];
      const double mean_md = b.md / b.m;
      const double Smm = b.mdd - b.md * mean_md;
      const bool mfit = Smm > 1e-12 * b.m * S.grid.h * S.grid.h;
      const double Svd[2] = {b.mvd[0] - b.mv[0] * mean_md, b.mvd[1] - b.mv[1] * mean_md};
      const int ia[3] = {0, 0, 1}, ib[3] = {0, 1, 1};
      for (int k = 0; k < 3; ++k) {
        double cov = b.mvv[k] - b.mv[ia[k]] * b.mv[ib[k]] / b.m;
        if (mfit) cov -= Svd[ia[k]] * Svd[ib[k]] / Smm;
        kin[k] = cov / A;
      }
    } else if (b.c == 1) {
      P.ux[s] = b.q[0];
    }
    P.sxx_kin[s] = kin[0];
    P.sxy_kin[s] = kin[1];
    P.syy_kin[s] = kin[2];
    P.sxx[s] = kin[0] + b.con[0] / A;
    P.sxy[s] = kin[1] + b.con[1] / A;
    P.syx[s] = kin[1] + b.con[2] / A;
    P.syy[s] = kin[2] + b.con[3] / A;
    P.p[s] = 0.5 * (P.sxx[s] + P.syy[s]);
    P.sigma[s] = -0.5 * (P.sxy[s] + P.syx[s]);
    P.N1[s] = P.p[s] != 0 ? 0.5 * (P.sxx[s] - P.syy[s]) / P.p[s] : nan;
  }
  const double h = S.grid.h;
  for (int s = 0; s < n; ++s) {
    if (n == 1) break;
    if (s == 0)
      P.gd[s] = (P.ux[1] - P.ux[0]) / h;
    else if (s == n - 1)
      P.gd[s] = (P.ux[s] - P.ux[s - 1]) / h;
    else
      P.gd[s] = (P.ux[s + 1] - P.ux[s - 1]) / (2 * h);
  }
  return P;
}

namespace {

// Weighted scatter of values v_b (weights w_b) about their least-squares
// line in the block index: sum w (v - trend)^2 (and the cross version).
struct Trend {
  double sw = 0, st = 0, stt = 0;
  void set(const std::vector<double>& w) {
    sw = st = stt = 0;
    for (std::size_t b = 0; b < w.size(); ++b) {
      const double t = static_cast<double>(b);
      sw += w[b];
      st += w[b] * t;
      stt += w[b] * t * t;
    }
  }
  // residuals r_b = v_b - (alpha + beta t_b)
  std::vector<double> residuals(const std::vector<double>& w, const std::vector<double>& v) const {
    double sv = 0, stv = 0;
    for (std::size_t b = 0; b < v.size(); ++b) {
      sv += w[b] * v[b];
      stv += w[b] * static_cast<double>(b) * v[b];
    }
    const double den = sw * stt - st * st;
    const double beta = den > 0 ? (sw * stv - st * sv) / den : 0.0;
    const double alpha = sw > 0 ? (sv - beta * st) / sw : 0.0;
    std::vector<double> r(v.size());
    for (std::size_t b = 0; b < v.size(); ++b) r[b] = w[b] > 0 ? v[b] - (alpha + beta * static_cast<double>(b)) : 0.0;
    return r;
  }
};

// Temperature of slab s: grain-count weights, blocks with two samples or
// more; the blocks' own T plus their mean velocities' scatter about the
// trend. Left as the summed blocks give it when no block qualifies.
void combine_temperature(const std::vector<ProfileSums>& blocks, const std::vector<Profiles>& block_profiles,
                         std::size_t s, Profiles& P) {
  const std::size_t nb = blocks.size();
  std::vector<double> wc(nb, 0.0), q[3];
  for (auto& v : q) v.assign(nb, 0.0);
  double within = 0, count = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    const SlabSums& B = blocks[b].slab[s];
    if (!(B.c >= 2) || !std::isfinite(block_profiles[b].T[s])) continue;
    wc[b] = B.c;
    for (int k = 0; k < 3; ++k) q[k][b] = B.q[k] / B.c;
    within += B.c * block_profiles[b].T[s];
    count += B.c;
  }
  if (!(count > 0)) return;
  Trend tr;
  tr.set(wc);
  double between = 0;
  const double wt[3] = {1.0, 1.0, 0.5};
  for (int k = 0; k < 3; ++k) {
    const auto r = tr.residuals(wc, q[k]);
    for (std::size_t b = 0; b < nb; ++b) between += wt[k] * wc[b] * r[b] * r[b];
  }
  P.T[s] = (within + between) / count;
}

// Kinetic stress of slab s: mass weights; every block's within part counts
// (zero where the slab was empty), plus the block means about their trend;
// the total stress and its invariants follow.
void combine_kinetic_stress(const std::vector<ProfileSums>& blocks, const std::vector<Profiles>& block_profiles,
                            const ProfileSums& total, std::size_t s, Profiles& P) {
  const std::size_t nb = blocks.size();
  const double area_samples = total.Lx * total.grid.h * static_cast<double>(total.samples);
  std::vector<double> wm(nb, 0.0), v[2];
  for (auto& x : v) x.assign(nb, 0.0);
  double kin[3] = {0, 0, 0};
  for (std::size_t b = 0; b < nb; ++b) {
    const SlabSums& B = blocks[b].slab[s];
    const Profiles& Pb = block_profiles[b];
    const double share = static_cast<double>(blocks[b].samples) / static_cast<double>(total.samples);
    if (B.m > 0 && B.c >= 2) {
      kin[0] += share * Pb.sxx_kin[s];
      kin[1] += share * Pb.sxy_kin[s];
      kin[2] += share * Pb.syy_kin[s];
      wm[b] = B.m;
      v[0][b] = B.mv[0] / B.m;
      v[1][b] = B.mv[1] / B.m;
    }
  }
  Trend tm;
  tm.set(wm);
  const auto rx = tm.residuals(wm, v[0]), ry = tm.residuals(wm, v[1]);
  for (std::size_t b = 0; b < nb; ++b) {
    kin[0] += wm[b] * rx[b] * rx[b] / area_samples;
    kin[1] += wm[b] * rx[b] * ry[b] / area_samples;
    kin[2] += wm[b] * ry[b] * ry[b] / area_samples;
  }
  P.sxx[s] += kin[0] - P.sxx_kin[s];
  P.sxy[s] += kin[1] - P.sxy_kin[s];
  P.syx[s] += kin[1] - P.sxy_kin[s];
  P.syy[s] += kin[2] - P.syy_kin[s];
  P.sxx_kin[s] = kin[0];
  P.sxy_kin[s] = kin[1];
  P.syy_kin[s] = kin[2];
  P.p[s] = 0.5 * (P.sxx[s] + P.syy[s]);
  P.sigma[s] = -0.5 * (P.sxy[s] + P.syx[s]);
  P.N1[s] = P.p[s] != 0 ? 0.5 * (P.sxx[s] - P.syy[s]) / P.p[s] : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

Profiles combine_blocks(const std::vector<ProfileSums>& blocks, const std::vector<Profiles>& block_profiles) {
  if (blocks.empty()) throw Error("no profile blocks to combine");
  if (blocks.size() != block_profiles.size()) throw Error("profile blocks and their profiles differ in number");
  ProfileSums total = blocks.front();
  for (std::size_t b = 1; b < blocks.size(); ++b) total += blocks[b];
  Profiles P = compute_profiles(total);
  if (total.samples == 0) return P;
  for (std::size_t s = 0; s < P.y.size(); ++s) {
    combine_temperature(blocks, block_profiles, s, P);
    combine_kinetic_stress(blocks, block_profiles, total, s, P);
  }
  return P;
}

}  // namespace cdrheo::measure
