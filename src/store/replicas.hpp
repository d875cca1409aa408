#pragma once
// Replicas of a state point: R runs of the same inputs with seeds seed,
// seed + 1, ..., seed + R - 1. Each is a point of its own in the cache (its
// key holds its seed), so replica 0 is the point run once, adding replicas
// never recomputes the ones already run, and a cluster runs them as separate
// array tasks. The sweeps combine them (measure/replica_mean.hpp).
#include <cstdint>

namespace cdrheo::app {

inline std::uint64_t replica_seed(std::uint64_t seed, int replica) {
  return seed + static_cast<std::uint64_t>(replica);
}

}  // namespace cdrheo::app
