#include "contact/verlet_list.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace cdrheo {

namespace {

std::uint64_t key(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

}  // namespace

void VerletList::build(const Grains& g, const LeesEdwardsCell& cell) {
  const std::size_t n = g.size();
  const double r_max = n ? *std::max_element(g.r.begin(), g.r.end()) : 0.0;
  cutoff_ = 2.0 * r_max + skin_;
  const double L = cell.L();
  if (n > 1 && cutoff_ >= L / 2)
    throw Error("cell of side " + std::to_string(L) + " is too small for its grains: it must exceed " +
                std::to_string(2 * cutoff_) + " (2 x (largest diameter + skin)); use more grains");

  pairs_.clear();
  auto consider = [&](std::uint32_t a, std::uint32_t b) {
    const Separation s = cell.separation(g.x[a], g.y[a], g.x[b], g.y[b]);
    const double d = std::sqrt(s.dx * s.dx + s.dy * s.dy);
    if (d - g.r[a] - g.r[b] < skin_) pairs_.push_back(a < b ? key(a, b) : key(b, a));
  };

  const int nc = static_cast<int>(std::floor(L / cutoff_));
  if (nc < 3) {  // small cells: all pairs
    for (std::uint32_t a = 0; a < n; ++a)
      for (std::uint32_t b = a + 1; b < n; ++b) consider(a, b);
  } else {
    const double cs = L / nc;
    std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nc) * nc);
    auto cell_of = [&](double v) { return std::clamp(static_cast<int>((v + L / 2) / cs), 0, nc - 1); };
    for (std::uint32_t a = 0; a < n; ++a) cells[cell_of(g.y[a]) * nc + cell_of(g.x[a])].push_back(a);
    for (std::uint32_t a = 0; a < n; ++a) {
      const int cy = cell_of(g.y[a]);
      for (int dyc = -1; dyc <= 1; ++dyc) {
        int row = cy + dyc;
        // Rows seen across the top (bottom) boundary are images shifted by
        // +offset (-offset): look where the shifted grains can be.
        double shift = 0.0;
        if (row >= nc) { row -= nc; shift = cell.offset(); }
        if (row < 0) { row += nc; shift = -cell.offset(); }
        const double xlo = g.x[a] - shift - cutoff_;
        const int c0 = static_cast<int>(std::floor((xlo + L / 2) / cs));
        int seen[3];
        int nseen = 0;
        for (int k = 0; k < 3; ++k) {
          const int col = ((c0 + k) % nc + nc) % nc;
          if (std::find(seen, seen + nseen, col) != seen + nseen) continue;
          seen[nseen++] = col;
          for (std::uint32_t b : cells[row * nc + col])
            if (b > a) consider(a, b);
        }
      }
    }
  }
  std::sort(pairs_.begin(), pairs_.end());
  ux_.assign(n, 0.0);
  uy_.assign(n, 0.0);
  max_disp2_ = 0.0;
  strain_since_build_ = 0.0;
  ++builds_;
}

void VerletList::note_step(const Grains& g, double dt, double strain_increment) {
  double m2 = max_disp2_;
  for (std::size_t k = 0; k < g.size(); ++k) {
    ux_[k] += dt * g.vx[k];
    uy_[k] += dt * g.vy[k];
    m2 = std::max(m2, ux_[k] * ux_[k] + uy_[k] * uy_[k]);
  }
  max_disp2_ = m2;
  strain_since_build_ += std::abs(strain_increment);
}

bool VerletList::needs_rebuild() const {
  if (builds_ == 0) return true;
  // A pair's gap can shrink by at most its relative displacement.
  return 2.0 * std::sqrt(max_disp2_) + strain_since_build_ * cutoff_ >= skin_;
}

}  // namespace cdrheo
