#pragma once
// The error bar a sheared cell's steady means carry (docs/errors.md): batch
// means over a window cut into a few long batches.
//
// Blocking (block_average.hpp) picks its level from a plateau it must see
// inside the window; the slowest mode of a sheared cell (its whole kinetic
// energy, correlated over 1.4-3 energy relaxation strains) has no plateau
// within 100 of them, and blocking stopped short of it (one run's errors
// 1.2-1.3x too small against replicas). Eight batches of a window that
// holds 100 relaxation strains are each 4-9 correlation times long, so
// their scatter carries the slow mode; the price is an error known to
// within 1/sqrt(14) (7 degrees of freedom), which the replicas of a point
// average down.
#include <cstddef>
#include <vector>

#include "measure/block_average.hpp"

namespace cdrheo::measure {

constexpr std::size_t kBatches = 8;

// Mean of all n samples of x, and the standard error from the scatter of the
// means of `batches` consecutive batches: batch b holds the samples
// [b n / batches, (b + 1) n / batches), so every sample counts and the
// lengths differ by at most one. block_size is the shortest batch's length.
// n < 2 * batches (fewer than two samples per batch): block_average's
// estimate instead. Throws cdrheo::Error for batches < 2.
MeanError batch_means(const std::vector<double>& x, std::size_t batches = kBatches);

}  // namespace cdrheo::measure
