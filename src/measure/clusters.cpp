#include "measure/clusters.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "base/error.hpp"
#include "core/rng.hpp"

namespace cdrheo::measure {

std::size_t NeighbourGraph::edges() const {
  std::size_t e = 0;
  for (const auto& a : adj) e += a.size();
  return e / 2;
}

NeighbourGraph near_neighbours(const Grains& g, const LeesEdwardsCell& cell, double gap_max) {
  const std::size_t n = g.size();
  double r_max = 0;
  for (double r : g.r) r_max = std::max(r_max, r);
  if (!(2 * r_max + gap_max < cell.L() / 2))
    throw Error("near_neighbours: the linking distance is not below half the cell side (minimum image)");
  NeighbourGraph graph;
  graph.adj.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Separation s = cell.separation(g.x[i], g.y[i], g.x[j], g.y[j]);
      const double reach = g.r[i] + g.r[j] + gap_max;
      if (s.dx * s.dx + s.dy * s.dy < reach * reach) {
        graph.adj[i].push_back(static_cast<std::uint32_t>(j));
        graph.adj[j].push_back(static_cast<std::uint32_t>(i));
      }
    }
  return graph;
}

std::vector<std::size_t> ClusterStats::histogram() const {
  std::vector<std::size_t> h(largest + 1, 0);
  for (std::size_t s : sizes) ++h[s];
  return h;
}

ClusterStats clusters(const NeighbourGraph& graph, const std::vector<char>& marked) {
  const std::size_t n = graph.size();
  if (marked.size() != n)
    throw Error("clusters: " + std::to_string(marked.size()) + " marks for " + std::to_string(n) + " grains");
  ClusterStats st;
  st.label.assign(n, -1);
  std::vector<std::uint32_t> stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (!marked[s] || st.label[s] >= 0) continue;
    const int c = static_cast<int>(st.sizes.size());
    std::size_t size = 0;
    stack.assign(1, static_cast<std::uint32_t>(s));
    st.label[s] = c;
    while (!stack.empty()) {
      const std::uint32_t k = stack.back();
      stack.pop_back();
      ++size;
      for (std::uint32_t j : graph.adj[k])
        if (marked[j] && st.label[j] < 0) {
          st.label[j] = c;
          stack.push_back(j);
        }
    }
    st.sizes.push_back(size);
  }
  std::sort(st.sizes.begin(), st.sizes.end(), std::greater<>());
  double s1 = 0, s2 = 0;
  for (std::size_t s : st.sizes) {
    s1 += static_cast<double>(s);
    s2 += static_cast<double>(s) * static_cast<double>(s);
    st.singletons += s == 1;
  }
  st.members = static_cast<std::size_t>(s1);
  st.largest = st.sizes.empty() ? 0 : st.sizes.front();
  st.mean_size = st.sizes.empty() ? 0.0 : s1 / static_cast<double>(st.sizes.size());
  st.weighted_mean_size = s1 > 0 ? s2 / s1 : 0.0;
  return st;
}

ClusterNull random_cluster_null(const NeighbourGraph& graph, std::size_t count, int trials, std::uint64_t seed) {
  const std::size_t n = graph.size();
  if (count > n) throw Error("random_cluster_null: more marked grains than grains");
  if (trials < 2) throw Error("random_cluster_null: at least 2 trials");
  Rng rng(seed);
  std::vector<std::uint32_t> perm(n);
  std::vector<char> mark(n);
  double m1 = 0, m2 = 0, w1 = 0, w2 = 0, l1 = 0, l2 = 0;
  for (int t = 0; t < trials; ++t) {
    // Partial Fisher-Yates: the first `count` entries are a uniform subset.
    std::iota(perm.begin(), perm.end(), 0u);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t j = k + static_cast<std::size_t>(rng.uniform() * static_cast<double>(n - k));
      std::swap(perm[k], perm[std::min(j, n - 1)]);
    }
    std::fill(mark.begin(), mark.end(), 0);
    for (std::size_t k = 0; k < count; ++k) mark[perm[k]] = 1;
    const ClusterStats st = clusters(graph, mark);
    m1 += st.mean_size;
    m2 += st.mean_size * st.mean_size;
    w1 += st.weighted_mean_size;
    w2 += st.weighted_mean_size * st.weighted_mean_size;
    const double l = static_cast<double>(st.largest);
    l1 += l;
    l2 += l * l;
  }
  const double T = trials;
  auto sd = [T](double s1, double s2) { return std::sqrt(std::max(0.0, (s2 - s1 * s1 / T) / (T - 1))); };
  ClusterNull out;
  out.trials = trials;
  out.mean_size = m1 / T;
  out.mean_size_sd = sd(m1, m2);
  out.weighted_mean_size = w1 / T;
  out.weighted_mean_size_sd = sd(w1, w2);
  out.largest = l1 / T;
  out.largest_sd = sd(l1, l2);
  return out;
}

SetOverlap set_overlap(const std::vector<char>& a, const std::vector<char>& b) {
  if (a.size() != b.size()) throw Error("set_overlap: the sets are of different grain counts");
  SetOverlap o;
  o.n = a.size();
  for (std::size_t k = 0; k < o.n; ++k) {
    o.a += a[k] != 0;
    o.b += b[k] != 0;
    o.both += a[k] && b[k];
  }
  if (o.n < 2) throw Error("set_overlap: needs at least 2 grains");
  const double N = static_cast<double>(o.n), A = static_cast<double>(o.a), B = static_cast<double>(o.b);
  o.expected = A * B / N;
  o.sd = std::sqrt(A * B * (N - A) * (N - B) / (N * N * (N - 1)));
  o.ratio = o.expected > 0 ? static_cast<double>(o.both) / o.expected : std::nan("");
  o.z = o.sd > 0 ? (static_cast<double>(o.both) - o.expected) / o.sd : std::nan("");
  const auto n1 = static_cast<unsigned>(o.a), n2 = static_cast<unsigned>(o.n - o.a), t = static_cast<unsigned>(o.b);
  const auto k = static_cast<unsigned>(o.both);
  o.p_upper = k == 0 ? 1.0 : gsl_cdf_hypergeometric_Q(k - 1, n1, n2, t);
  o.p_lower = gsl_cdf_hypergeometric_P(k, n1, n2, t);
  const std::size_t uni = o.a + o.b - o.both;
  o.jaccard = uni > 0 ? static_cast<double>(o.both) / static_cast<double>(uni) : 0.0;
  return o;
}

}  // namespace cdrheo::measure
