// Spatial order of the grains (core/grain_order.hpp): the order is a function
// of positions and ids only, the reordering keeps every grain whole, and a
// shear run does not depend on the memory order its state came in: a state
// shuffled at random (grains, contacts and Verlet data reindexed) continues
// bit for bit like the original, which also checks that warm-start impulses
// follow their pair through the re-sort at the next list rebuild.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "core/grain_order.hpp"
#include "core/rng.hpp"
#include "scene/packing.hpp"
#include "scene/simple_shear.hpp"

using namespace cdrheo;

namespace {

std::vector<std::uint32_t> random_permutation(std::size_t n, std::uint64_t seed) {
  std::vector<std::uint32_t> p(n);
  std::iota(p.begin(), p.end(), 0u);
  Rng rng(seed);
  for (std::size_t k = n - 1; k > 0; --k) std::swap(p[k], p[static_cast<std::size_t>(rng.uniform() * (k + 1))]);
  return p;
}

// The same state with grain order[k] stored at place k.
ShearState reorder(ShearState s, const std::vector<std::uint32_t>& order) {
  std::vector<std::uint32_t> place(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) place[order[k]] = static_cast<std::uint32_t>(k);
  permute_grains(s.grains, order);
  // Contacts keep i < j in the new numbering, as a rebuilt list has them;
  // swapping i and j flips n and t together and leaves P_n and P_t alone.
  for (std::size_t k = 0; k < s.ci.size(); ++k) {
    s.ci[k] = place[s.ci[k]];
    s.cj[k] = place[s.cj[k]];
    if (s.ci[k] > s.cj[k]) std::swap(s.ci[k], s.cj[k]);
  }
  std::vector<double> ux(order.size()), uy(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    ux[k] = s.verlet.ux[order[k]];
    uy[k] = s.verlet.uy[order[k]];
  }
  s.verlet.ux = ux;
  s.verlet.uy = uy;
  for (auto& key : s.verlet.pairs) {
    const std::uint64_t a = place[key >> 32], b = place[key & 0xffffffffu];
    key = a < b ? (a << 32) | b : (b << 32) | a;
  }
  std::sort(s.verlet.pairs.begin(), s.verlet.pairs.end());
  return s;
}

}  // namespace

TEST(GrainOrder, SortsByCellThenIdAndKeepsGrainsWhole) {
  Packing pk = make_packing(400, 0.8, Material{}, 3);
  const double L = pk.cell.L();
  const OrderGrid grid{-L / 2, -L / 2, L, L, 8, 8};
  Grains shuffled = pk.grains;
  permute_grains(shuffled, random_permutation(shuffled.size(), 9));
  Grains a = pk.grains, b = shuffled;
  permute_grains(a, spatial_order(a, grid));
  permute_grains(b, spatial_order(b, grid));
  EXPECT_EQ(a.id, b.id) << "the order must not depend on the incoming order";
  EXPECT_EQ(a.x, b.x);
  auto cell = [&](std::size_t k) {
    return std::clamp(static_cast<int>((a.y[k] + L / 2) / (L / 8)), 0, 7) * 8 +
           std::clamp(static_cast<int>((a.x[k] + L / 2) / (L / 8)), 0, 7);
  };
  for (std::size_t k = 1; k < a.size(); ++k) {
    ASSERT_LE(cell(k - 1), cell(k)) << k;
    if (cell(k - 1) == cell(k)) {
      ASSERT_LT(a.id[k - 1], a.id[k]) << k;
    }
  }
  const Grains back = in_id_order(b);
  EXPECT_EQ(back.x, pk.grains.x);
  EXPECT_EQ(back.y, pk.grains.y);
  EXPECT_EQ(back.r, pk.grains.r);
  EXPECT_EQ(back.inv_m, pk.grains.inv_m);
  EXPECT_EQ(back.id, pk.grains.id);
}

class MemoryOrder : public testing::TestWithParam<double> {};

TEST_P(MemoryOrder, ShuffledStateContinuesBitForBit) {
  Packing pk = make_packing(400, 0.8, Material{}, 7);
  ShearParams p;
  p.mu = GetParam();
  SimpleShear a(p, pk.grains, pk.cell);
  // Stop where the next step rebuilds the list (and re-sorts), after one
  // rebuild already happened so that impulses are carried over.
  while (a.steps() < 10 || !a.verlet().needs_rebuild()) {
    a.step();
    ASSERT_LT(a.steps(), 2000) << "no list rebuild";
  }
  const ShearState shuffled = reorder(a.save_state(), random_permutation(pk.grains.size(), 5));
  ASSERT_NE(shuffled.grains.x, a.grains().x);
  SimpleShear b(p, pk.grains, pk.cell);
  b.load_state(shuffled);
  for (int k = 0; k < 40; ++k) {
    a.step();
    b.step();
  }
  const Grains &ga = a.grains(), &gb = b.grains();
  EXPECT_EQ(ga.id, gb.id);
  EXPECT_EQ(ga.x, gb.x);
  EXPECT_EQ(ga.y, gb.y);
  EXPECT_EQ(ga.vx, gb.vx);
  EXPECT_EQ(ga.vy, gb.vy);
  EXPECT_EQ(ga.w, gb.w);
  EXPECT_EQ(a.contacts().i, b.contacts().i);
  EXPECT_EQ(a.contacts().pn, b.contacts().pn);
  EXPECT_EQ(a.contacts().pt, b.contacts().pt);
}

INSTANTIATE_TEST_SUITE_P(Friction, MemoryOrder, testing::Values(0.0, 0.4));
