#pragma once
// Self-contained checkpoints of a shear run: the dynamical state (positions,
// velocities, warm-start impulses, Verlet list, Lees-Edwards offset, step
// count), the series so far, the snapshots taken, and the run's key (inputs
// and code version). Continuing from one is bit-identical to an
// uninterrupted run (tests/unit/test_checkpoint.cpp). There is no RNG state:
// the run draws no random numbers after the packing.
#include <cstdint>
#include <string>
#include <vector>

#include "run/shear_point.hpp"
#include "run/shear_series.hpp"
#include "scene/simple_shear.hpp"

namespace cdrheo::app {

struct ShearCheckpoint {
  std::string key;  // point_key() of the run it belongs to
  ShearState sim;
  ShearSampler::State sampler;
  std::int64_t capped = 0;
  double worst_overlap = 0, wall_seconds = 0, packing_seconds = 0;
  std::vector<Snapshot> snapshots;
};

// Atomic (temporary name, then rename).
void save_checkpoint(const std::string& path, const ShearCheckpoint& c);

// Throws cdrheo::Error with a one-line message for a missing, corrupt or
// foreign file (not a cdrheo checkpoint).
ShearCheckpoint load_checkpoint(const std::string& path);

}  // namespace cdrheo::app
