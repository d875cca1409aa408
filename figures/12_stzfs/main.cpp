// Figure 12 (stzfs): grains that moved non-affinely (large D^2_min, Falk &
// Langer; paper Section V.B.2) drawn black, four panels from ONE steady
// state configuration of simple shear: (a) strain 0 -> 0.05, (b) 0.1 ->
// 0.15, (c) 0 -> 0.15, (d) 0 -> -0.05, the shear reversed from the same
// state. The paper: the non-affine regions form clusters, of about the same
// size in (a) and (b), larger in (c); in (d) of the same size as in (a) but
// at different locations, i.e. the zones have an orientation (STZs).
//
// The configuration is the last snapshot of the mu = 0 sweep point at
// nu = 0.80 (the cached point figures 1, 6, 7 and 13 use). The continuation
// runs (run/shear_continuation.hpp) use the point's own step, tolerance and
// skin; (d) is a forward run of the mirrored configuration, mirrored back.
//
// D^2 is the paper's sum over the neighbours within 2 <D> of the grain in
// the earlier configuration. Black: D^2 above one reference value for the
// four panels, exceeded by a fixed fraction (--black-fraction) of the 3N
// values pooled over the three panels of strain interval 0.05, (a), (b) and
// (d). Clusters, overlaps of the black sets against chance, also with each
// panel cut at its own top fraction: analysis/nonaffine.hpp. The same
// analysis runs from every snapshot of the point (an ensemble for error
// bars), and, as a round-off probe, once more from the drawn snapshot at
// gamma_dot = 1e-2 (the same trajectory in exact arithmetic).
//
// Two checks of what sets the locations (HDF5 only): the variant with the
// other start velocities (--start-velocities keep, the default, continues
// with the snapshot's peculiar velocities; zero starts every grain on the
// affine flow), and the "ballistic" map, D^2 of r -> r + v~ dt from the
// snapshot's velocities alone, compared with (a), (b), (d).
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/nonaffine.hpp"
#include "figkit/nonaffine_output.hpp"
#include "figkit/snapshot_figure.hpp"

using namespace cdrheo;

namespace {

struct Options {
  double control_gd = 1e-2;
  app::NonaffineSettings st;
  std::string start = "keep";
};

void add_options(app::Cli& cli, Options& o) {
  cli.add_range("--black-fraction", o.st.black_fraction, 0.0, 1.0,
                "fraction of the 3N D^2 values pooled over panels a, b, d (interval 0.05) above the reference value", "",
                true, true);
  cli.add_positive("--link-gap", o.st.link_gap, "black grains with a gap below this are one cluster", "<D>");
  cli.add_positive("--cutoff", o.st.cutoff, "D^2 neighbours: centre distance below this (paper: 2 <D>)", "length");
  cli.add_count("--null-trials", o.st.null_trials, 2, "random placements for the cluster-size null");
  cli.add_nonneg("--control-gamma-dot", o.control_gd,
                 "shear rate of the round-off control run from the drawn snapshot (0: none)", "1/time");
  cli.add_flag("--per-neighbour", o.st.per_neighbour, "threshold D^2 / (number of neighbours) instead of D^2");
  cli.add_choice("--start-velocities", o.start, {"keep", "zero"},
                 "continuation runs start with the snapshot's velocities (keep) or with every grain on the affine "
                 "flow (zero); the other choice is analysed too, as a variant");
}

// The runs and maps from every snapshot of the point, the velocities zeroed or kept.
void continue_and_compare(const app::NonaffineFigure& f, bool zero_v, std::uint64_t seed,
                          std::vector<app::ShearBothWays>& runs, std::vector<app::NonaffineComparison>& maps) {
  const auto& snapshots = f.source->result.snapshots;
  runs.resize(snapshots.size());
  maps.resize(snapshots.size());
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    const app::Snapshot& s = snapshots[k];
    runs[k] = app::panel_runs(zero_v ? app::on_affine_flow(s) : s, f.point->shear, f.settings.mean_diameter);
    maps[k] = app::compare_nonaffine_maps(app::panel_intervals(runs[k]), app::kPanelsOfInterval005, f.settings,
                                          seed * 1000 + k);
  }
}

// The drawn snapshot's runs repeated at gamma_dot (velocities scaled): the
// same trajectory in exact arithmetic, so the maps differ by round-off only.
void control(app::NonaffineFigure& f, double gamma_dot, std::uint64_t seed) {
  f.control_gamma_dot = gamma_dot;
  f.control_diff.assign(4, {});
  if (!f.have_control()) return;
  ShearParams p = f.point->shear;
  p.gamma_dot = gamma_dot;
  app::Snapshot start = app::with_rate_scaled(f.drawn_snapshot(), gamma_dot / f.point->shear.gamma_dot);
  f.control_runs = app::panel_runs(f.zero_velocities ? app::on_affine_flow(start) : start, p, f.settings.mean_diameter);
  f.control = app::compare_nonaffine_maps(app::panel_intervals(f.control_runs), app::kPanelsOfInterval005, f.settings,
                                          seed * 1000 + f.runs.size() - 1);
  f.control_diff = app::map_differences(f.control, f.drawn());
}

void analyse(app::NonaffineFigure& f, double control_gd, std::uint64_t seed) {
  continue_and_compare(f, f.zero_velocities, seed, f.runs, f.maps);
  continue_and_compare(f, !f.zero_velocities, seed, f.variant_runs, f.variant_maps);
  app::check_mirror_frame(f.runs.back().reversed, f.drawn().maps[3], f.settings.cutoff);
  control(f, control_gd, seed);
  f.sensitivity = app::nonaffine_sensitivity(app::panel_intervals(f.runs.back()), app::kPanelsOfInterval005,
                                             f.settings, {0.05, 0.10, 0.15, 0.20, 0.30}, f.drawn());
  const auto& snapshots = f.source->result.snapshots;
  for (std::size_t k = 0; k < snapshots.size(); ++k)
    f.ballistic.push_back(app::compare_ballistic(snapshots[k], 0.05 / f.point->shear.gamma_dot, f.settings,
                                                 f.kept_velocity_maps()[k], app::kPanelsOfInterval005));
}

void draw(const app::SnapshotFigure& f, const Options& o) {
  app::NonaffineFigure fig;
  fig.point = &f.point;
  fig.source = &f.source;
  fig.settings = o.st;
  fig.settings.mean_diameter = f.point.material.mean_diameter();
  fig.zero_velocities = o.start == "zero";
  analyse(fig, o.control_gd, f.common.seed);
  app::write_nonaffine_tables(f.out, fig);
  app::write_nonaffine_h5(f.out, fig);
  if (!f.common.quiet) app::print_nonaffine_summary(fig);
  app::golden_nonaffine(f.out, fig);
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig12_stzfs", argc, argv, [](app::Cli& cli) {
    Options o;
    app::SnapshotFigureSpec spec{"fig12_stzfs", CDRHEO_FIGURE_DIR,
                                 "packing fraction (the nearest point of the figure's first friction sweep, mu = 0 in the paper's study)"};
    spec.add_options = [&](app::Cli& c) { add_options(c, o); };
    spec.inputs = [&] {
      char s[160];
      std::snprintf(s, sizeof s, " cutoff=%g black_fraction=%g link_gap=%g per_neighbour=%d", o.st.cutoff,
                    o.st.black_fraction, o.st.link_gap, o.st.per_neighbour ? 1 : 0);
      return std::string(s);
    };
    return app::run_snapshot_figure(cli, spec, [&](const app::SnapshotFigure& f) { draw(f, o); });
  });
}
