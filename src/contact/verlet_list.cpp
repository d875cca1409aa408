#include "contact/verlet_list.hpp"

#include <algorithm>
#include <cmath>

#include "base/error.hpp"

namespace cdrheo {

namespace {

std::uint64_t key(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

}  // namespace

// The cell-list search shared by both geometries. Cells are at least the
// cutoff wide and tall, so every partner of grain a within the cutoff lies in
// the 3 x 3 block of cells around it: rows cy-1..cy+1 (wrapped with the row
// shift when periodic, dropped past the ends when open) and, in each row, the
// (at most 3, deduplicated when the grid has fewer columns) columns that
// cover [x_a - shift - cutoff, x_a - shift + cutoff].
template <class Geometry>
void VerletList::build_grid(const Grains& g, const Geometry& geo, const Grid& G) {
  const std::size_t n = g.size();
  const int ncx = G.ncx, ncy = G.ncy;
  auto col_of = [&](double v) { return std::clamp(static_cast<int>((v - G.x0) / G.csx), 0, ncx - 1); };
  auto row_of = [&](double v) { return std::clamp(static_cast<int>((v - G.y0) / G.csy), 0, ncy - 1); };
  // Grains by cell, compressed (counting sort: no allocation per cell, each
  // cell's grains in increasing index).
  const std::size_t cells = static_cast<std::size_t>(ncx) * ncy;
  cell_begin_.assign(cells + 1, 0);
  cell_of_.resize(n);
  for (std::uint32_t a = 0; a < n; ++a) {
    cell_of_[a] = static_cast<std::uint32_t>(row_of(g.y[a]) * ncx + col_of(g.x[a]));
    ++cell_begin_[cell_of_[a] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_begin_[c + 1] += cell_begin_[c];
  cell_grains_.resize(n);
  cell_fill_.assign(cell_begin_.begin(), cell_begin_.end() - 1);
  for (std::uint32_t a = 0; a < n; ++a) cell_grains_[cell_fill_[cell_of_[a]]++] = a;
  for (std::uint32_t a = 0; a < n; ++a) {
    const std::size_t first = pairs_.size();
    const int cy = static_cast<int>(cell_of_[a]) / ncx;
    for (int dyc = -1; dyc <= 1; ++dyc) {
      int row = cy + dyc;
      // Rows seen across the top (bottom) boundary are images shifted by
      // +row_shift (-row_shift): look where the shifted grains can be.
      double shift = 0.0;
      if (row >= ncy) {
        if (!G.periodic_y) continue;
        row -= ncy;
        shift = G.row_shift;
      }
      if (row < 0) {
        if (!G.periodic_y) continue;
        row += ncy;
        shift = -G.row_shift;
      }
      const double xlo = g.x[a] - shift - cutoff_;
      const int c0 = static_cast<int>(std::floor((xlo - G.x0) / G.csx));
      int c0_wrapped = c0 % ncx;  // one division per row, not two per column
      if (c0_wrapped < 0) c0_wrapped += ncx;
      int seen[3];
      int nseen = 0;
      for (int k = 0; k < 3; ++k) {
        int col = c0_wrapped + k;
        while (col >= ncx) col -= ncx;
        if (std::find(seen, seen + nseen, col) != seen + nseen) continue;
        seen[nseen++] = col;
        const std::size_t cell = static_cast<std::size_t>(row) * ncx + col;
        for (std::uint32_t q = cell_begin_[cell]; q < cell_begin_[cell + 1]; ++q) {
          const std::uint32_t b = cell_grains_[q];
          if (b <= a) continue;
          const Separation s = geo.separation(g.x[a], g.y[a], g.x[b], g.y[b]);
          const double d2 = s.dx * s.dx + s.dy * s.dy, reach = g.r[a] + g.r[b] + skin_;
          // Far beyond the reach by much more than round-off: out without the
          // square root; the rest take the exact test below.
          if (d2 > reach * reach * (1.0 + 1e-9)) continue;
          if (std::sqrt(d2) - g.r[a] - g.r[b] < skin_) pairs_.push_back(key(a, b));
        }
      }
    }
    // Grain a's partners, found cell by cell, in increasing order: the list
    // is then sorted by (a, b) as a whole.
    std::sort(pairs_.begin() + static_cast<std::ptrdiff_t>(first), pairs_.end());
  }
}

void VerletList::reset_motion(std::size_t n) {
  ux_.assign(n, 0.0);
  uy_.assign(n, 0.0);
  max_disp2_ = 0.0;
  strain_since_build_ = 0.0;
  ++builds_;
}

double VerletList::cutoff_for(const Grains& g) const {
  const double r_max = g.size() ? *std::max_element(g.r.begin(), g.r.end()) : 0.0;
  return 2.0 * r_max + skin_;
}

void VerletList::build(const Grains& g, const LeesEdwardsCell& cell) {
  const std::size_t n = g.size();
  cutoff_ = cutoff_for(g);
  const double L = cell.L();
  if (n > 1 && cutoff_ >= L / 2)
    throw Error("cell of side " + std::to_string(L) + " is too small for its grains: it must exceed " +
                std::to_string(2 * cutoff_) + " (2 x (largest diameter + skin)); use more grains");

  pairs_.clear();
  const int nc = static_cast<int>(std::floor(L / cutoff_));
  if (nc < 3) {  // small cells: all pairs, found in sorted order
    for (std::uint32_t a = 0; a < n; ++a)
      for (std::uint32_t b = a + 1; b < n; ++b) {
        const Separation s = cell.separation(g.x[a], g.y[a], g.x[b], g.y[b]);
        const double d = std::sqrt(s.dx * s.dx + s.dy * s.dy);
        if (d - g.r[a] - g.r[b] < skin_) pairs_.push_back(key(a, b));
      }
  } else {
    // Square grid over the primitive cell [-L/2, L/2)^2, rows periodic, the
    // rows across the top shifted by the image offset.
    Grid grid;
    grid.ncx = grid.ncy = nc;
    grid.x0 = grid.y0 = -L / 2;
    grid.csx = grid.csy = L / nc;
    grid.periodic_y = true;
    grid.row_shift = cell.offset();
    build_grid(g, cell, grid);
  }
  reset_motion(n);
}

void VerletList::build(const Grains& g, const PeriodicStrip& strip) {
  const std::size_t n = g.size();
  cutoff_ = cutoff_for(g);
  const double Lx = strip.Lx();
  if (n > 1 && cutoff_ >= Lx / 2)
    throw Error("strip of width " + std::to_string(Lx) + " is too narrow for its grains: it must exceed " +
                std::to_string(2 * cutoff_) + " (2 x (largest diameter + skin))");
  pairs_.clear();
  if (n > 1) {
    const auto [ylo, yhi] = std::minmax_element(g.y.begin(), g.y.end());
    const double span = *yhi - *ylo;
    if (!(span / cutoff_ < 1e7))
      throw Error("grains spread over a height of " + std::to_string(span) +
                  ": a grain has escaped (is the time step far too large?)");
    // Columns over [0, Lx), at least `cutoff` wide; rows from the lowest
    // grain up, exactly `cutoff` tall (the top row takes the rest), open.
    Grid grid;
    grid.ncx = std::max(1, static_cast<int>(std::floor(Lx / cutoff_)));
    grid.csx = Lx / grid.ncx;
    grid.x0 = 0.0;
    grid.y0 = *ylo;
    grid.csy = cutoff_;
    grid.ncy = std::max(1, static_cast<int>(std::floor(span / cutoff_)));
    grid.periodic_y = false;
    build_grid(g, strip, grid);
  }
  reset_motion(n);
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
