#include "analysis/nonaffine.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "base/error.hpp"
#include "measure/statistics.hpp"

namespace cdrheo::app {

double pooled_threshold(const std::vector<const std::vector<double>*>& maps, double fraction) {
  std::vector<double> all;
  for (const auto* m : maps) all.insert(all.end(), m->begin(), m->end());
  std::sort(all.begin(), all.end(), std::greater<>());
  const auto K = static_cast<std::size_t>(std::lround(fraction * static_cast<double>(all.size())));
  if (K < 1 || K >= all.size()) throw Error("the black fraction leaves no grain black or every grain black");
  return 0.5 * (all[K - 1] + all[K]);
}

std::vector<char> top_fraction(const std::vector<double>& v, double fraction) {
  const double ref = pooled_threshold({&v}, fraction);
  std::vector<char> marked(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) marked[i] = v[i] > ref;
  return marked;
}

namespace {

NonaffineMap d2_map(const NonaffineInterval& iv, double cutoff) {
  NonaffineMap P;
  P.earlier = iv.earlier;
  P.d2 = measure::d2min(iv.earlier->grains, iv.earlier->cell, iv.later->grains, iv.later->cell, cutoff);
  for (std::size_t i = 0; i < P.d2.d2.size(); ++i)
    if (!std::isfinite(P.d2.d2[i]))
      throw Error("map " + iv.name + ": grain " + std::to_string(i) +
                  " has no affine fit (fewer than 2 neighbours within the cutoff)");
  return P;
}

// Black grains of one map at the reference value, their clusters and null.
void mark_black(NonaffineMap& P, double ref, const NonaffineSettings& s, std::uint64_t seed) {
  const auto& v = P.values(s.per_neighbour);
  P.black.assign(v.size(), 0);
  std::size_t nb = 0;
  for (std::size_t i = 0; i < v.size(); ++i) nb += (P.black[i] = v[i] > ref);
  P.fraction = static_cast<double>(nb) / static_cast<double>(v.size());
  P.graph = measure::near_neighbours(P.earlier->grains, P.earlier->cell, s.link_gap * s.mean_diameter);
  P.clusters = measure::clusters(P.graph, P.black);
  P.null = measure::random_cluster_null(P.graph, nb, s.null_trials, seed);
}

void compare_pairs(NonaffineComparison& c, bool per_neighbour, double fraction) {
  const std::size_t n = c.maps.size();
  std::vector<std::vector<char>> own(n);
  for (std::size_t k = 0; k < n; ++k) own[k] = top_fraction(c.maps[k].values(per_neighbour), fraction);
  c.overlap.assign(n, std::vector<measure::SetOverlap>(n));
  c.own_quantile.assign(n, std::vector<measure::SetOverlap>(n));
  c.spearman.assign(n, std::vector<double>(n, 0.0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      c.own_quantile[i][j] = measure::set_overlap(own[i], own[j]);
      c.overlap[i][j] = measure::set_overlap(c.maps[i].black, c.maps[j].black);
      c.spearman[i][j] = measure::spearman(c.maps[i].values(per_neighbour), c.maps[j].values(per_neighbour));
    }
}

}  // namespace

NonaffineComparison compare_nonaffine_maps(const std::vector<NonaffineInterval>& intervals,
                                           const std::vector<std::size_t>& pooled, const NonaffineSettings& s,
                                           std::uint64_t seed) {
  NonaffineComparison c;
  c.per_neighbour = s.per_neighbour;
  for (const auto& iv : intervals) c.maps.push_back(d2_map(iv, s.cutoff));
  std::vector<const std::vector<double>*> pool;
  for (std::size_t k : pooled) pool.push_back(&c.maps.at(k).values(s.per_neighbour));
  c.d2_ref = pooled_threshold(pool, s.black_fraction);
  for (std::size_t k = 0; k < c.maps.size(); ++k) mark_black(c.maps[k], c.d2_ref, s, seed + k);
  compare_pairs(c, s.per_neighbour, s.black_fraction);
  return c;
}

NonaffineSensitivity nonaffine_sensitivity(const std::vector<NonaffineInterval>& intervals,
                                           const std::vector<std::size_t>& pooled, const NonaffineSettings& s,
                                           const std::vector<double>& fractions, const NonaffineComparison& chosen) {
  NonaffineSensitivity out;
  out.fractions = fractions;
  NonaffineSettings cheap = s;
  cheap.null_trials = 2;
  for (double f : fractions) {
    cheap.black_fraction = f;
    out.at_fraction.push_back(compare_nonaffine_maps(intervals, pooled, cheap, 1));
  }
  cheap.black_fraction = s.black_fraction;
  cheap.per_neighbour = !s.per_neighbour;
  out.other_normalisation = compare_nonaffine_maps(intervals, pooled, cheap, 1);
  for (std::size_t k = 0; k < chosen.maps.size(); ++k) {
    std::size_t same = 0;
    const auto &a = out.other_normalisation.maps[k].black, &b = chosen.maps[k].black;
    for (std::size_t i = 0; i < a.size(); ++i) same += a[i] && b[i];
    out.common_black.push_back(same);
  }
  return out;
}

BallisticComparison compare_ballistic(const Snapshot& start, double dt, const NonaffineSettings& s,
                                      const NonaffineComparison& c, const std::vector<std::size_t>& maps) {
  const Grains& g0 = start.grains;
  Grains g1 = g0;
  for (std::size_t i = 0; i < g1.size(); ++i) {
    g1.x[i] += g0.vx[i] * dt;
    g1.y[i] += g0.vy[i] * dt;
    start.cell.wrap(g1.x[i], g1.y[i]);
  }
  const auto d = measure::d2min(g0, start.cell, g1, start.cell, s.cutoff);
  const auto& v = s.per_neighbour ? d.d2_per_neighbour : d.d2;
  const std::vector<char> black = top_fraction(v, s.black_fraction);
  BallisticComparison out;
  for (std::size_t k : maps) {
    const NonaffineMap& P = c.maps.at(k);
    out.overlap.push_back(measure::set_overlap(black, P.black));
    out.spearman.push_back(measure::spearman(v, P.values(s.per_neighbour)));
  }
  return out;
}

std::vector<MapDifference> map_differences(const NonaffineComparison& c, const NonaffineComparison& reference) {
  std::vector<MapDifference> out(c.maps.size());
  for (std::size_t k = 0; k < c.maps.size(); ++k) {
    const NonaffineMap &P = c.maps[k], &R = reference.maps.at(k);
    for (std::size_t i = 0; i < P.black.size(); ++i) {
      out[k].flips += P.black[i] != R.black[i];
      out[k].max_rel_d2 = std::max(out[k].max_rel_d2, std::abs(P.d2.d2[i] - R.d2.d2[i]) / R.d2.d2[i]);
    }
  }
  return out;
}

double threshold_margin(const NonaffineComparison& c) {
  double margin = 1e300;
  for (const auto& P : c.maps)
    for (double x : P.values(c.per_neighbour)) margin = std::min(margin, std::abs(x / c.d2_ref - 1));
  return margin;
}

void check_mirror_frame(const ShearContinuation& reversed, const NonaffineMap& map, double cutoff) {
  if (reversed.engine_at.empty()) throw Error("mirror check: the run was not reversed");
  const Snapshot &a = reversed.engine_start, &b = reversed.engine_at.front();
  const auto dm = measure::d2min(a.grains, a.cell, b.grains, b.cell, cutoff);
  double worst = 0;
  for (std::size_t i = 0; i < dm.d2.size(); ++i)
    worst = std::max(worst, std::abs(dm.d2[i] - map.d2.d2[i]) / (map.d2.d2[i] + 1e-300));
  if (worst > 1e-8) throw Error("mirror check failed: D^2 differs by " + std::to_string(worst) + " between frames");
}

}  // namespace cdrheo::app
