#include "core/grain_order.hpp"

#include <algorithm>
#include <numeric>

namespace cdrheo {

std::vector<std::uint32_t> spatial_order(const Grains& g, const OrderGrid& grid) {
  const std::size_t n = g.size();
  const double sx = grid.cols / grid.width, sy = grid.rows / grid.height;
  std::vector<std::uint64_t> key(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto col = static_cast<std::uint64_t>(std::clamp(static_cast<int>((g.x[k] - grid.x0) * sx), 0, grid.cols - 1));
    const auto row = static_cast<std::uint64_t>(std::clamp(static_cast<int>((g.y[k] - grid.y0) * sy), 0, grid.rows - 1));
    key[k] = ((row * static_cast<std::uint64_t>(grid.cols) + col) << 32) | g.id[k];
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  return order;
}

void permute_grains(Grains& g, const std::vector<std::uint32_t>& order) {
  std::vector<double> tmp(order.size());
  for (auto* v : {&g.x, &g.y, &g.vx, &g.vy, &g.w, &g.r, &g.m, &g.inv_m, &g.inv_I}) {
    for (std::size_t k = 0; k < order.size(); ++k) tmp[k] = (*v)[order[k]];
    v->swap(tmp);
  }
  std::vector<std::uint32_t> id(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) id[k] = g.id[order[k]];
  g.id.swap(id);
}

Grains in_id_order(const Grains& g) {
  std::vector<std::uint32_t> order(g.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return g.id[a] < g.id[b]; });
  Grains out = g;
  permute_grains(out, order);
  return out;
}

}  // namespace cdrheo
