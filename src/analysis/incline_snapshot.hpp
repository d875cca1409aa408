#pragma once
// Statistics of the final configuration of a steady incline run (figure 2):
// the packing fraction of the run's bulk slabs in it, the area-weighted mean
// velocity of the flowing grains along the slope (Q / h), and how much the
// flow rate fluctuates over the run's averaging window.
#include <cstddef>

#include "run/incline_point.hpp"

namespace cdrheo::app {

struct InclineSnapshotStats {
  double top = 0;                // highest edge y + r of a flowing grain
  int bulk_slabs = 0;            // the run's bulk slabs found in the snapshot's slab grid
  double nu_bulk = 0, nu_sd = 0; // mean and SD of their packing fractions
  double u_mean = 0;             // sum r^2 v_x / sum r^2 over the flowing grains
  std::size_t window_rows = 0;   // series rows of the averaging window
  double flow_rate_rel_sd = 0;   // SD / mean of the flow rate over those rows
};

// Throws cdrheo::Error if the snapshot holds fewer than 2 bulk slabs.
InclineSnapshotStats incline_snapshot_stats(const InclinePoint& pt, const InclineResult& r);

}  // namespace cdrheo::app
