#pragma once
// Replicas of a state point: R runs of the same inputs with seeds seed,
// seed + 1, ..., seed + R - 1. Each is a point of its own in the cache (its
// key holds its seed), so replica 0 is the point run once, adding replicas
// never recomputes the ones already run, and a cluster runs them as separate
// array tasks. The sweeps combine them (measure/replica_mean.hpp).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "base/error.hpp"

namespace cdrheo::app {

inline std::uint64_t replica_seed(std::uint64_t seed, int replica) {
  return seed + static_cast<std::uint64_t>(replica);
}

// Replica r of a point; a continued shear point (ShearPoint::start_from)
// continues replica r of its predecessor, so each replica is a chain of its own.
template <class Point>
Point replica_of(const Point& p, int r) {
  Point q = p;
  q.seed = replica_seed(p.seed, r);
  if constexpr (requires { p.start_from; })
    if (p.start_from) q.start_from = std::make_shared<const Point>(replica_of(*p.start_from, r));
  return q;
}

// Every point's replicas, point after point: entry k * R + r is replica r
// of point k (a shear or an incline point: anything with a seed).
template <class Point>
std::vector<Point> replica_tasks(const std::vector<Point>& points, int replicas) {
  if (replicas < 1) throw Error("replicas must be >= 1, got " + std::to_string(replicas));
  std::vector<Point> tasks;
  for (const Point& p : points)
    for (int r = 0; r < replicas; ++r) tasks.push_back(replica_of(p, r));
  return tasks;
}

}  // namespace cdrheo::app
