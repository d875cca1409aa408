#include "measure/d2min.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include "base/error.hpp"

namespace cdrheo::measure {

namespace {

// index in `later` of every id of `earlier`.
std::vector<std::size_t> match_ids(const Grains& earlier, const Grains& later) {
  const std::size_t n = earlier.size();
  if (later.size() != n)
    throw Error("D2min: the configurations hold " + std::to_string(n) + " and " + std::to_string(later.size()) +
                " grains");
  std::unordered_map<std::uint32_t, std::size_t> where;
  where.reserve(2 * n);
  for (std::size_t k = 0; k < n; ++k)
    if (!where.emplace(later.id[k], k).second)
      throw Error("D2min: grain id " + std::to_string(later.id[k]) + " appears twice in the later configuration");
  std::vector<std::size_t> map(n);
  std::vector<char> used(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const auto it = where.find(earlier.id[k]);
    if (it == where.end())
      throw Error("D2min: grain id " + std::to_string(earlier.id[k]) + " is missing from the later configuration");
    if (used[it->second]++)
      throw Error("D2min: grain id " + std::to_string(earlier.id[k]) + " appears twice in the earlier configuration");
    map[k] = it->second;
  }
  return map;
}

}  // namespace

D2minResult d2min(const Grains& earlier, const LeesEdwardsCell& cell_earlier, const Grains& later,
                  const LeesEdwardsCell& cell_later, double cutoff) {
  const std::size_t n = earlier.size();
  const std::vector<std::size_t> map = match_ids(earlier, later);
  if (!(cutoff > 0)) throw Error("D2min: the neighbour cutoff must be positive");
  if (!(cutoff < cell_earlier.L() / 2) || !(cutoff < cell_later.L() / 2))
    throw Error("D2min: the neighbour cutoff " + std::to_string(cutoff) + " is not below half the cell side " +
                std::to_string(cell_earlier.L() / 2) + " (minimum image)");

  // Neighbour lists in the earlier configuration: all pairs through the
  // cell's minimum image (O(N^2): a few million separations at N = 2500).
  std::vector<std::vector<std::size_t>> nb(n);
  const double c2 = cutoff * cutoff;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Separation s = cell_earlier.separation(earlier.x[i], earlier.y[i], earlier.x[j], earlier.y[j]);
      if (s.dx * s.dx + s.dy * s.dy < c2) {
        nb[i].push_back(j);
        nb[j].push_back(i);
      }
    }

  D2minResult out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.d2.assign(n, nan);
  out.d2_per_neighbour.assign(n, nan);
  out.neighbours.assign(n, 0);
  out.jxx.assign(n, nan);
  out.jxy.assign(n, nan);
  out.jyx.assign(n, nan);
  out.jyy.assign(n, nan);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t m = nb[i].size();
    out.neighbours[i] = static_cast<int>(m);
    if (m < 2) continue;
    // Rows: d_n(t - dt) in A, d_n(t) in B; B ~ A J^T.
    Eigen::MatrixX2d A(m, 2), B(m, 2);
    const std::size_t li = map[i];
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t j = nb[i][k], lj = map[j];
      const Separation s0 = cell_earlier.separation(earlier.x[i], earlier.y[i], earlier.x[j], earlier.y[j]);
      const Separation s1 = cell_later.separation(later.x[li], later.y[li], later.x[lj], later.y[lj]);
      A(k, 0) = s0.dx;
      A(k, 1) = s0.dy;
      B(k, 0) = s1.dx;
      B(k, 1) = s1.dy;
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixX2d> qr(A);
    if (qr.rank() < 2) continue;
    const Eigen::Matrix2d Jt = qr.solve(B);
    // The residual from the vectors themselves (not from the normal
    // equations), so an exactly affine motion gives D^2 at round-off.
    const Eigen::MatrixX2d R = B - A * Jt;
    const double d2 = R.squaredNorm();
    out.d2[i] = d2;
    out.d2_per_neighbour[i] = d2 / static_cast<double>(m);
    out.jxx[i] = Jt(0, 0);
    out.jxy[i] = Jt(1, 0);
    out.jyx[i] = Jt(0, 1);
    out.jyy[i] = Jt(1, 1);
  }
  return out;
}

void mirror_x(Grains& g, LeesEdwardsCell& cell) {
  cell.set_offset(-cell.offset());
  for (std::size_t k = 0; k < g.size(); ++k) {
    g.x[k] = -g.x[k];
    cell.wrap(g.x[k], g.y[k]);  // only x = -L/2 (mapped to L/2) moves
    g.vx[k] = -g.vx[k];
    g.w[k] = -g.w[k];
  }
}

}  // namespace cdrheo::measure
