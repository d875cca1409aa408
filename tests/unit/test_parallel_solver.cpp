// The striped parallel NLGS: the classes of one phase share no grain, and a
// run gives bit-identical states for 1, 2 and 4 threads (Box2D-style
// determinism test), with and without friction, and with Anderson mixing.
#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "contact/stripes.hpp"
#include "scene/packing.hpp"
#include "scene/simple_shear.hpp"

using namespace cdrheo;

namespace {

std::uint64_t hash_state(const SimpleShear& s) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&](const std::vector<double>& v) {
    for (double x : v) {
      std::uint64_t b;
      std::memcpy(&b, &x, sizeof b);
      h = (h ^ b) * 1099511628211ULL;
    }
  };
  const Grains& g = s.grains();
  for (const auto* v : {&g.x, &g.y, &g.vx, &g.vy, &g.w}) mix(*v);
  mix(s.contacts().pn);
  mix(s.contacts().pt);
  return h;
}

}  // namespace

TEST(ParallelSolver, PhasesHaveIndependentClasses) {
  Packing pk = make_packing(900, 0.8, Material{}, 5);
  ShearParams p;
  SimpleShear s(p, pk.grains, pk.cell);
  for (int k = 0; k < 20; ++k) s.step();
  const ContactSet& c = s.contacts();
  ASSERT_FALSE(c.class_begin.empty()) << "N = 900 should be striped";
  ASSERT_EQ(c.class_begin.back(), c.size());
  for (std::size_t q = 0; q + 1 < c.phase_begin.size(); ++q) {
    // Every grain is touched by at most one class of the phase.
    std::vector<long> owner(s.grains().size(), -1);
    for (std::size_t k = c.phase_begin[q]; k < c.phase_begin[q + 1]; ++k)
      for (std::size_t m = c.class_begin[k]; m < c.class_begin[k + 1]; ++m)
        for (auto gi : {c.i[m], c.j[m]}) {
          EXPECT_TRUE(owner[gi] == -1 || owner[gi] == static_cast<long>(k)) << "grain " << gi << " phase " << q;
          owner[gi] = static_cast<long>(k);
        }
  }
}

TEST(ParallelSolver, SmallCellIsSerial) {
  Packing pk = make_packing(20, 0.8, Material{}, 5);  // L = 6.3: fewer than 4 stripes of one cutoff
  ShearParams p;
  SimpleShear s(p, pk.grains, pk.cell);
  s.step();
  EXPECT_TRUE(s.contacts().class_begin.empty());
}

class ThreadCounts : public testing::TestWithParam<double> {};

TEST_P(ThreadCounts, BitIdenticalFor1And2And4Threads) {
  Packing pk = make_packing(900, 0.8, Material{}, 11);
  std::vector<std::uint64_t> hashes;
  for (unsigned threads : {1u, 2u, 4u}) {
    ShearParams p;
    p.mu = GetParam();
    p.threads = threads;
    SimpleShear s(p, pk.grains, pk.cell);
    // 100 steps include list rebuilds; more only slows the oversubscribed
    // 4-thread case (4 spinning threads on 2 cores under ctest -j2).
    for (int k = 0; k < 100; ++k) s.step();
    hashes.push_back(hash_state(s));
  }
  EXPECT_EQ(hashes[0], hashes[1]);
  EXPECT_EQ(hashes[0], hashes[2]);
}

INSTANTIATE_TEST_SUITE_P(Friction, ThreadCounts, testing::Values(0.0, 0.4));

// Anderson mixing runs on one thread between barriers: still the same bits.
TEST(ParallelSolver, AndersonMixedSolveIsBitIdenticalFor1And2And4Threads) {
  Packing pk = make_packing(900, 0.8, Material{}, 11);
  std::vector<std::uint64_t> hashes;
  for (unsigned threads : {1u, 2u, 4u}) {
    ShearParams p;
    p.mu = 0.4;
    p.threads = threads;
    p.anderson = 5;
    SimpleShear s(p, pk.grains, pk.cell);
    for (int k = 0; k < 30; ++k) s.step();
    hashes.push_back(hash_state(s));
  }
  EXPECT_EQ(hashes[0], hashes[1]);
  EXPECT_EQ(hashes[0], hashes[2]);
}
