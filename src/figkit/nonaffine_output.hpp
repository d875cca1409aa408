#pragma once
// Figure 12's non-affine maps (analysis/nonaffine.hpp) as files: its four
// panels and the pairs of panels it reports, the continuations the panels
// need, the gnuplot tables, the HDF5 file, the summary on stderr and the
// golden entries.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "analysis/nonaffine.hpp"
#include "figkit/figure_output.hpp"
#include "run/shear_continuation.hpp"
#include "store/snapshot_point.hpp"

namespace cdrheo::app {

// The panels, each one map over a strain interval counted from the snapshot.
struct NonaffinePanel {
  const char* key;    // a b c d
  const char* label;  // strain interval
  double from, to;
};
inline constexpr NonaffinePanel kNonaffinePanels[4] = {{"a", "0 → 0.05", 0.0, 0.05},
                                                       {"b", "0.1 → 0.15", 0.10, 0.15},
                                                       {"c", "0 → 0.15", 0.0, 0.15},
                                                       {"d", "0 → −0.05", 0.0, -0.05}};
// The pairs reported: (a,b) same direction later, (a,c) nested intervals,
// (a,d) reversed shear, (b,c), (b,d) and (c,d) for completeness.
inline constexpr std::size_t kNonaffinePairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
// The panels of strain interval 0.05, (a), (b), (d): the reference value is
// pooled over them, and the ballistic map (over 0.05) is compared with them.
inline const std::vector<std::size_t> kPanelsOfInterval005 = {0, 1, 3};

// The runs the panels need from one configuration: forward to 0.05, 0.10
// and 0.15, reversed to 0.05.
ShearBothWays panel_runs(const Snapshot& start, const ShearParams& p, double mean_diameter);
// The panels' intervals over those runs, in panel order.
std::vector<NonaffineInterval> panel_intervals(const ShearBothWays& runs);

// Everything the figure writes. The maps point into the runs: fill the
// vectors in place (moving them keeps the addresses, copying does not).
struct NonaffineFigure {
  const ShearPoint* point = nullptr;
  const SnapshotPoint* source = nullptr;  // the cached point; its last snapshot is drawn
  NonaffineSettings settings;
  bool zero_velocities = false;  // the main runs start on the affine flow (the variant keeps the velocities)
  // Per snapshot of the point: the runs and their maps, and the variant with
  // the other start velocities.
  std::vector<ShearBothWays> runs, variant_runs;
  std::vector<NonaffineComparison> maps, variant_maps;
  NonaffineSensitivity sensitivity;            // of the drawn snapshot
  std::vector<BallisticComparison> ballistic;  // per snapshot, against the kept-velocity maps
  // Round-off control: the drawn snapshot's runs at another gamma_dot (0: none).
  double control_gamma_dot = 0;
  ShearBothWays control_runs;
  NonaffineComparison control;
  std::vector<MapDifference> control_diff;  // per panel, against the drawn maps (zeros without control)

  bool have_control() const { return control_gamma_dot > 0; }
  const NonaffineComparison& drawn() const { return maps.back(); }
  const Snapshot& drawn_snapshot() const { return source->result.snapshots.back(); }
  // The maps of the runs that kept the snapshots' velocities.
  const std::vector<NonaffineComparison>& kept_velocity_maps() const { return zero_velocities ? variant_maps : maps; }
};

// panel_<key>.dat (the grains of each panel's earlier configuration),
// labels.gp (titles, overlap and info lines as gnuplot variables) and
// summary.dat (one row per panel).
void write_nonaffine_tables(const FigureOutput& out, const NonaffineFigure& f);

// fig12_stzfs.h5: the point, then under /stzfs the drawn snapshot's panels
// and overlaps, the sensitivity, the ensemble over the snapshots, the
// variant, the ballistic map and the control.
void write_nonaffine_h5(const FigureOutput& out, const NonaffineFigure& f);

// The summary on stderr.
void print_nonaffine_summary(const NonaffineFigure& f);

// Golden entries: the drawn snapshot's black fractions and the overlap
// ratios of (a,b) and (a,d), tolerances from the control (see the .cpp).
void golden_nonaffine(FigureOutput& out, const NonaffineFigure& f);

}  // namespace cdrheo::app
