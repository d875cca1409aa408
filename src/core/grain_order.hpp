#pragma once
// Memory order of the grains. The solver touches the velocities of the two
// grains of each contact; with the grains stored in spatial order (row-major
// over a grid of cells) neighbours sit on nearby cache lines, and the grains
// of one horizontal stripe of the parallel solver share no cache line with
// those of a distant stripe. Grains::id keeps the identity of every grain,
// so anything that follows grains in time matches them by id.
#include <cstdint>
#include <vector>

#include "core/grains.hpp"

namespace cdrheo {

// A grid of `rows` x `cols` cells over [x0, x0 + width) x [y0, y0 + height).
struct OrderGrid {
  double x0 = 0, y0 = 0, width = 1, height = 1;
  int rows = 1, cols = 1;
};

// order[k] = index of the grain that goes to place k: by cell (row-major,
// rows from the bottom), and by id inside a cell, so the order depends only
// on positions and identities, never on the order the grains came in.
std::vector<std::uint32_t> spatial_order(const Grains& g, const OrderGrid& grid);

// Moves grain order[k] to place k, for every per-grain array (id included).
void permute_grains(Grains& g, const std::vector<std::uint32_t>& order);

// A copy with the grains sorted by id: the order of the packing they came
// from, for outputs that are compared grain by grain.
Grains in_id_order(const Grains& g);

}  // namespace cdrheo
