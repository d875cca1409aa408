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
// runs use the point's own step, tolerance and skin. The engine shears only
// with gamma_dot > 0, so (d) is a forward run of the MIRRORED configuration
// (x -> -x, v~_x -> -v~_x, w~ -> -w~, offset -> -offset), mirrored back.
//
// D^2 is the paper's sum over the neighbours within 2 <D> of the grain in
// the earlier configuration. Black: D^2 above a reference value that is the
// same for the four panels, the value exceeded by a fixed fraction
// (--black-fraction) of the 3N values pooled over the three panels of
// strain interval 0.05, (a), (b) and (d). Clusters:
// black grains linked when their gap in the earlier configuration is below
// --link-gap <D>. Overlaps of the black sets against the hypergeometric null
// (two random sets of the same sizes), also with each panel cut at its own
// top fraction (locations only, sizes equal). The same analysis runs from
// every snapshot of the point (an ensemble for error bars), and, as a
// round-off probe, once more from the drawn snapshot at gamma_dot = 1e-2
// (the same trajectory in exact arithmetic).
//
// Two checks of what sets the locations (HDF5 only): the variant with the
// other start velocities (--start-velocities keep, the default, continues
// with the snapshot's peculiar velocities; zero starts every grain on the
// affine flow), and the "ballistic" map, D^2 of r -> r + v~ dt from the
// snapshot's velocities alone, compared with (a), (b), (d).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "store/shear_record.hpp"
#include "cli/cli.hpp"
#include "store/snapshot_point.hpp"
#include "figkit/figure_output.hpp"
#include "study/density_sweeps.hpp"
#include "base/error.hpp"
#include "io/table.hpp"
#include "measure/clusters.hpp"
#include "measure/d2min.hpp"

using namespace cdrheo;

namespace {

struct Config {
  Grains g;
  LeesEdwardsCell cell;
};

// The continuation runs from one snapshot: forward to 0.05, 0.10, 0.15 and
// the mirrored run to 0.05, mirrored back (so all in the original frame).
struct Runs {
  Config s0, f05, f10, f15, r05;
  Config r05_mirror_frame, s0_mirror;  // the reversed run as the engine saw it
  long steps = 0, capped = 0;
  double worst_overlap = 0;  // largest overlap / <D>
  double seconds = 0;
};

long steps_for(double strain, double h) {
  const long k = std::lround(strain / h);
  if (k < 1 || std::abs(static_cast<double>(k) * h - strain) > 1e-9 * strain)
    throw Error("strain " + std::to_string(strain) + " is not a whole number of steps of " + std::to_string(h));
  return k;
}

// zero_velocities: start from the positions only, every grain moving with
// the affine flow (v~ = 0, w~ = 0), instead of the snapshot's velocities.
Runs continue_runs(Grains g0, const LeesEdwardsCell& c0, const ShearParams& p, double mean_diameter,
                   bool zero_velocities) {
  const auto t0 = std::chrono::steady_clock::now();
  if (zero_velocities)
    for (auto* v : {&g0.vx, &g0.vy, &g0.w}) std::fill(v->begin(), v->end(), 0.0);
  Runs out;
  out.s0 = {g0, c0};
  const long k05 = steps_for(0.05, p.dstrain), k10 = steps_for(0.10, p.dstrain), k15 = steps_for(0.15, p.dstrain);
  auto track = [&](const SimpleShear& sim) {
    ++out.steps;
    out.capped += sim.last().converged ? 0 : 1;
    out.worst_overlap = std::max(out.worst_overlap, -sim.last().min_gap / mean_diameter);
  };
  {
    SimpleShear sim(p, g0, c0);
    while (sim.steps() < k15) {
      sim.step();
      track(sim);
      if (sim.steps() == k05) out.f05 = {sim.grains_by_id(), sim.cell()};
      if (sim.steps() == k10) out.f10 = {sim.grains_by_id(), sim.cell()};
    }
    out.f15 = {sim.grains_by_id(), sim.cell()};
  }
  {
    Grains m = g0;
    LeesEdwardsCell mc = c0;
    measure::mirror_x(m, mc);
    out.s0_mirror = {m, mc};
    SimpleShear sim(p, m, mc);
    while (sim.steps() < k05) {
      sim.step();
      track(sim);
    }
    out.r05_mirror_frame = {sim.grains_by_id(), sim.cell()};
    Grains back = sim.grains_by_id();
    LeesEdwardsCell bc = sim.cell();
    measure::mirror_x(back, bc);
    out.r05 = {back, bc};
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

struct PanelDef {
  const char* key;    // a b c d
  const char* label;  // strain interval
  double from, to;
};
const PanelDef kPanels[4] = {{"a", "0 → 0.05", 0.0, 0.05},
                             {"b", "0.1 → 0.15", 0.10, 0.15},
                             {"c", "0 → 0.15", 0.0, 0.15},
                             {"d", "0 → −0.05", 0.0, -0.05}};

struct Panel {
  const Config* earlier = nullptr;
  measure::D2minResult d2;
  std::vector<char> black;
  measure::NeighbourGraph graph;
  measure::ClusterStats cl;
  measure::ClusterNull null;
  double fraction = 0;
};

struct Analysis {
  Panel p[4];
  double d2_ref = 0;
  measure::SetOverlap ov[4][4];
  // Each panel thresholded at its own top black_fraction (sizes equal by
  // construction): compares locations only, whatever the panels' sizes.
  measure::SetOverlap own[4][4];
  double spearman[4][4] = {};
};

// The reference value: midway between the K-th and (K+1)-th largest of the
// pooled values, K = round(fraction * pooled count), so exactly K pooled
// values lie above it. D^2 grows faster than the strain interval (median
// 0.1 for 0.05, 0.56 for 0.15 at N = 400), so pooling (c) in would leave
// (a), (b), (d) nearly white: the pool is the three panels of equal
// interval 0.05, whose fractions can then still differ from each other.
double pooled_threshold(const std::vector<const std::vector<double>*>& maps, double fraction) {
  std::vector<double> all;
  for (const auto* m : maps) all.insert(all.end(), m->begin(), m->end());
  std::sort(all.begin(), all.end(), std::greater<>());
  const auto K = static_cast<std::size_t>(std::lround(fraction * static_cast<double>(all.size())));
  if (K < 1 || K >= all.size()) throw Error("--black-fraction leaves no grain black or every grain black");
  return 0.5 * (all[K - 1] + all[K]);
}

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t k = 0; k < idx.size(); ++k) r[idx[k]] = static_cast<double>(k);
  return r;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const auto ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size()), m = (n - 1) / 2;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    sab += (ra[k] - m) * (rb[k] - m);
    saa += (ra[k] - m) * (ra[k] - m);
    sbb += (rb[k] - m) * (rb[k] - m);
  }
  return sab / std::sqrt(saa * sbb);
}

struct Settings {
  double cutoff = 2.8;          // 2 <D>
  double black_fraction = 0.1;  // pooled
  double link_gap = 0.2;        // <D>
  int null_trials = 200;
  bool per_neighbour = false;   // threshold on D^2 / neighbours instead of D^2
  double mean_diameter = 1.4;
};

Analysis analyse(const Runs& runs, const Settings& s, std::uint64_t seed) {
  Analysis an;
  const Config* pairs[4][2] = {{&runs.s0, &runs.f05}, {&runs.f10, &runs.f15}, {&runs.s0, &runs.f15}, {&runs.s0, &runs.r05}};
  for (int k = 0; k < 4; ++k) {
    Panel& P = an.p[k];
    P.earlier = pairs[k][0];
    P.d2 = measure::d2min(pairs[k][0]->g, pairs[k][0]->cell, pairs[k][1]->g, pairs[k][1]->cell, s.cutoff);
    for (std::size_t i = 0; i < P.d2.d2.size(); ++i)
      if (!std::isfinite(P.d2.d2[i]))
        throw Error("panel " + std::string(kPanels[k].key) + ": grain " + std::to_string(i) +
                    " has no affine fit (fewer than 2 neighbours within the cutoff)");
  }
  auto values = [&](int k) -> const std::vector<double>& { return s.per_neighbour ? an.p[k].d2.d2_per_neighbour : an.p[k].d2.d2; };
  // Pooled over the three panels of strain interval 0.05 (a, b, d); (c),
  // three times longer, is measured against the same value.
  an.d2_ref = pooled_threshold({&values(0), &values(1), &values(3)}, s.black_fraction);
  for (int k = 0; k < 4; ++k) {
    Panel& P = an.p[k];
    const auto& v = values(k);
    P.black.assign(v.size(), 0);
    std::size_t nb = 0;
    for (std::size_t i = 0; i < v.size(); ++i) nb += (P.black[i] = v[i] > an.d2_ref);
    P.fraction = static_cast<double>(nb) / static_cast<double>(v.size());
    P.graph = measure::near_neighbours(P.earlier->g, P.earlier->cell, s.link_gap * s.mean_diameter);
    P.cl = measure::clusters(P.graph, P.black);
    P.null = measure::random_cluster_null(P.graph, nb, s.null_trials, seed + static_cast<std::uint64_t>(k));
  }
  std::vector<char> own[4];
  for (int k = 0; k < 4; ++k) {
    const auto& v = values(k);
    const double ref = pooled_threshold({&v}, s.black_fraction);
    own[k].resize(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) own[k][i] = v[i] > ref;
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      an.own[i][j] = measure::set_overlap(own[i], own[j]);
      an.ov[i][j] = measure::set_overlap(an.p[i].black, an.p[j].black);
      an.spearman[i][j] = spearman(values(i), values(j));
    }
  return an;
}

double mean_of(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }
double sd_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean_of(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

std::string pair_name(int i, int j) { return std::string(kPanels[i].key) + kPanels[j].key; }

// The pairs reported: (a,b) same direction later, (a,c) nested intervals,
// (a,d) reversed shear, (b,d) and (c,d) for completeness.
const int kPairs[][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

void write_ensemble(io::H5Writer& h5, const std::string& ge, const std::vector<Runs>& runs,
                    const std::vector<Analysis>& an, const std::vector<double>& sstrain) {
  h5.dataset(ge + "/snapshot_strain", sstrain);
  auto series = [&](auto get) {
    std::vector<double> v;
    for (const auto& a : an) v.push_back(get(a));
    return v;
  };
  auto put = [&](const std::string& name, const std::vector<double>& v) {
    h5.dataset(ge + "/" + name, v);
    h5.attr(ge, name + "_mean", mean_of(v));
    h5.attr(ge, name + "_sd", sd_of(v));
  };
  put("D2_ref", series([](const Analysis& a) { return a.d2_ref; }));
  for (int k = 0; k < 4; ++k) {
    const std::string p = kPanels[k].key;
    put("fraction_" + p, series([k](const Analysis& a) { return a.p[k].fraction; }));
    put("cluster_mean_" + p, series([k](const Analysis& a) { return a.p[k].cl.mean_size; }));
    put("cluster_weighted_mean_" + p, series([k](const Analysis& a) { return a.p[k].cl.weighted_mean_size; }));
    put("cluster_weighted_mean_null_" + p, series([k](const Analysis& a) { return a.p[k].null.weighted_mean_size; }));
    put("cluster_ratio_to_null_" + p, series([k](const Analysis& a) {
          return a.p[k].null.weighted_mean_size > 0 ? a.p[k].cl.weighted_mean_size / a.p[k].null.weighted_mean_size
                                                     : std::nan("");
        }));
    put("cluster_largest_" + p, series([k](const Analysis& a) { return static_cast<double>(a.p[k].cl.largest); }));
  }
  for (const auto& pr : kPairs) {
    const int i = pr[0], j = pr[1];
    const std::string nm = pair_name(i, j);
    put("overlap_ratio_" + nm, series([i, j](const Analysis& a) { return a.ov[i][j].ratio; }));
    put("overlap_z_" + nm, series([i, j](const Analysis& a) { return a.ov[i][j].z; }));
    put("overlap_p_upper_" + nm, series([i, j](const Analysis& a) { return a.ov[i][j].p_upper; }));
    put("spearman_" + nm, series([i, j](const Analysis& a) { return a.spearman[i][j]; }));
    put("own_quantile_ratio_" + nm, series([i, j](const Analysis& a) { return a.own[i][j].ratio; }));
    put("own_quantile_z_" + nm, series([i, j](const Analysis& a) { return a.own[i][j].z; }));
  }
  std::vector<double> capped, worst;
  for (const auto& rr : runs) {
    capped.push_back(static_cast<double>(rr.capped));
    worst.push_back(rr.worst_overlap);
  }
  h5.dataset(ge + "/run_capped_steps", capped);
  h5.dataset(ge + "/run_max_overlap_over_D", worst);
}

void print_ensemble(const std::vector<Analysis>& an, const char* title) {
  std::fprintf(stderr, "  %s, over %zu snapshots (mean +- sd):\n", title, an.size());
  for (int k = 0; k < 4; ++k) {
    std::vector<double> f, w, q, l;
    for (const auto& a : an) {
      f.push_back(a.p[k].fraction);
      w.push_back(a.p[k].cl.weighted_mean_size);
      q.push_back(a.p[k].cl.weighted_mean_size / a.p[k].null.weighted_mean_size);
      l.push_back(static_cast<double>(a.p[k].cl.largest));
    }
    std::fprintf(stderr,
                 "    (%s) fraction %.3f +- %.3f  weighted cluster %.2f +- %.2f  (/random %.2f +- %.2f)  largest %.1f +- %.1f\n",
                 kPanels[k].key, mean_of(f), sd_of(f), mean_of(w), sd_of(w), mean_of(q), sd_of(q), mean_of(l), sd_of(l));
  }
  for (const auto& pr : kPairs) {
    std::vector<double> ra, z, rho, ora, oz;
    for (const auto& a : an) {
      ra.push_back(a.ov[pr[0]][pr[1]].ratio);
      z.push_back(a.ov[pr[0]][pr[1]].z);
      rho.push_back(a.spearman[pr[0]][pr[1]]);
      ora.push_back(a.own[pr[0]][pr[1]].ratio);
      oz.push_back(a.own[pr[0]][pr[1]].z);
    }
    std::fprintf(stderr,
                 "    (%s,%s) ratio %.2f +- %.2f  z %.2f +- %.2f  spearman %.3f +- %.3f  own-quantile ratio %.2f +- %.2f z %.2f +- %.2f\n",
                 kPanels[pr[0]].key, kPanels[pr[1]].key, mean_of(ra), sd_of(ra), mean_of(z), sd_of(z), mean_of(rho),
                 sd_of(rho), mean_of(ora), sd_of(ora), mean_of(oz), sd_of(oz));
  }
}

// The non-affinity the snapshot's velocities alone would produce over the
// interval (r -> r + v~ dt, no contacts, the affine flow drops out of D^2),
// compared with the measured maps (a), (b), (d): how much of the common
// part of (a) and (d) is inherited from the starting velocities.
struct Ballistic {
  measure::SetOverlap ov[3];
  double rho[3] = {};
};
Ballistic ballistic(const Grains& g0, const LeesEdwardsCell& cell, double dt, const Settings& s, const Analysis& keep) {
  Grains g1 = g0;
  for (std::size_t i = 0; i < g1.size(); ++i) {
    g1.x[i] += g0.vx[i] * dt;
    g1.y[i] += g0.vy[i] * dt;
    cell.wrap(g1.x[i], g1.y[i]);
  }
  const auto d = measure::d2min(g0, cell, g1, cell, s.cutoff);
  const auto& v = s.per_neighbour ? d.d2_per_neighbour : d.d2;
  const double ref = pooled_threshold({&v}, s.black_fraction);
  std::vector<char> black(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) black[i] = v[i] > ref;
  Ballistic out;
  const int panels[3] = {0, 1, 3};
  for (int q = 0; q < 3; ++q) {
    const Panel& P = keep.p[panels[q]];
    out.ov[q] = measure::set_overlap(black, P.black);
    out.rho[q] = spearman(v, s.per_neighbour ? P.d2.d2_per_neighbour : P.d2.d2);
  }
  return out;
}

struct BallisticSummary {
  double ratio = 0, ratio_sd = 0, z = 0, rho = 0;
};

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("fig12_stzfs", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    app::SweepSettings sw;
    app::add_sweep_options(cli, sw);
    double nu = 0.80, control_gd = 1e-2;
    Settings st;
    cli.add_range("--nu", nu, 0.0, 0.9, "packing fraction (the nearest point of the mu = 0 sweep)", "dimensionless",
                  true, true);
    cli.add_range("--black-fraction", st.black_fraction, 0.0, 1.0,
                  "fraction of the 3N D^2 values pooled over panels a, b, d (interval 0.05) above the reference value", "", true,
                  true);
    cli.add_positive("--link-gap", st.link_gap, "black grains with a gap below this are one cluster", "<D>");
    cli.add_positive("--cutoff", st.cutoff, "D^2 neighbours: centre distance below this (paper: 2 <D>)", "length");
    cli.add_count("--null-trials", st.null_trials, 2, "random placements for the cluster-size null");
    cli.add_nonneg("--control-gamma-dot", control_gd,
                   "shear rate of the round-off control run from the drawn snapshot (0: none)", "1/time");
    cli.add_flag("--per-neighbour", st.per_neighbour, "threshold D^2 / (number of neighbours) instead of D^2");
    std::string start = "keep";
    cli.add_choice("--start-velocities", start, {"keep", "zero"},
                   "continuation runs start with the snapshot's velocities (keep) or with every grain on the affine "
                   "flow (zero); the other choice is analysed too, as a variant");
    cli.parse();
    sw.base.seed = common.seed;
    const auto t0 = std::chrono::steady_clock::now();
    const app::ShearPoint pt = app::sweep_point_at(sw, false, nu);
    st.mean_diameter = pt.material.mean_diameter();
    const bool zero_v = start == "zero";

    char inputs[320];
    std::snprintf(inputs, sizeof inputs,
                  "N=%zu nu=%g mu=%g strain=%g window=[%g,%g] dstrain=%g tol=%g cutoff=%g black_fraction=%g "
                  "link_gap=%g per_neighbour=%d",
                  pt.n, pt.nu, pt.shear.mu, pt.strain, pt.avg_from, pt.strain, pt.shear.dstrain, pt.shear.tol,
                  st.cutoff, st.black_fraction, st.link_gap, st.per_neighbour ? 1 : 0);
    app::FigureOutput out(cli, "fig12_stzfs", inputs, CDRHEO_FIGURE_DIR);

    const app::SnapshotPoint sp = app::load_snapshot_point(pt, sw.cache_dir, "fig12_stzfs", common.quiet);
    const app::ShearPointResult& r = sp.result;
    const std::string& distrust = sp.distrust;
    const std::size_t N = pt.n;

    // ---- every snapshot (the last one is the figure)
    const std::size_t ns = r.snapshots.size();
    std::vector<Runs> runs(ns);
    std::vector<Analysis> an(ns);
    for (std::size_t k = 0; k < ns; ++k) {
      runs[k] = continue_runs(r.snapshots[k].grains, r.snapshots[k].cell, pt.shear, st.mean_diameter, zero_v);
      an[k] = analyse(runs[k], st, common.seed * 1000 + k);
    }
    std::vector<Runs> vruns(ns);
    std::vector<Analysis> van(ns);
    for (std::size_t k = 0; k < ns; ++k) {
      vruns[k] = continue_runs(r.snapshots[k].grains, r.snapshots[k].cell, pt.shear, st.mean_diameter, !zero_v);
      van[k] = analyse(vruns[k], st, common.seed * 1000 + k);
    }
    BallisticSummary ballistic_summary[3];
    const Runs& R = runs.back();
    const Analysis& A = an.back();
    const app::Snapshot& sn = r.snapshots.back();

    // Self-check of the mirror trick: (d) computed in the engine's (mirrored)
    // frame equals (d) in the original frame grain by grain.
    {
      const auto dm = measure::d2min(R.s0_mirror.g, R.s0_mirror.cell, R.r05_mirror_frame.g, R.r05_mirror_frame.cell,
                                     st.cutoff);
      double worst = 0;
      for (std::size_t i = 0; i < N; ++i)
        worst = std::max(worst, std::abs(dm.d2[i] - A.p[3].d2.d2[i]) / (A.p[3].d2.d2[i] + 1e-300));
      if (worst > 1e-8) throw Error("mirror check failed: D^2 differs by " + std::to_string(worst) + " between frames");
    }

    // ---- round-off control: the same runs at another gamma_dot (velocities scaled)
    bool have_control = control_gd > 0;
    Analysis C;
    Runs RC;
    std::size_t flips[4] = {0, 0, 0, 0};
    double d2_reldiff[4] = {0, 0, 0, 0};
    if (have_control) {
      ShearParams pc = pt.shear;
      pc.gamma_dot = control_gd;
      Grains g = sn.grains;
      const double scale = control_gd / pt.shear.gamma_dot;
      for (std::size_t i = 0; i < N; ++i) {
        g.vx[i] *= scale;
        g.vy[i] *= scale;
        g.w[i] *= scale;
      }
      RC = continue_runs(g, sn.cell, pc, st.mean_diameter, zero_v);
      C = analyse(RC, st, common.seed * 1000 + ns - 1);
      for (int k = 0; k < 4; ++k)
        for (std::size_t i = 0; i < N; ++i) {
          flips[k] += C.p[k].black[i] != A.p[k].black[i];
          d2_reldiff[k] = std::max(d2_reldiff[k], std::abs(C.p[k].d2.d2[i] - A.p[k].d2.d2[i]) / A.p[k].d2.d2[i]);
        }
    }

    // ---- tables for gnuplot: one per panel, the grains of its earlier configuration
    const auto hdr = out.header_lines();
    for (int k = 0; k < 4; ++k) {
      const Panel& P = A.p[k];
      const Grains& g = P.earlier->g;
      std::vector<double> black(N), d2(N), lab(N);
      for (std::size_t i = 0; i < N; ++i) {
        black[i] = P.black[i];
        d2[i] = st.per_neighbour ? P.d2.d2_per_neighbour[i] : P.d2.d2[i];
        lab[i] = P.cl.label[i];
      }
      io::write_table(out.file(std::string("panel_") + kPanels[k].key + ".dat"),
                      {"x", "y", "r", "black", "D2", "cluster"}, {g.x, g.y, g.r, black, d2, lab}, hdr);
    }
    const double L = sn.cell.L();
    {
      // Panel titles and the overlap line, as gnuplot variables.
      std::ofstream lab(out.file("labels.gp"));
      lab << "# generated by fig12_stzfs\n";
      lab << "L = " << L << "\n";
      for (int k = 0; k < 4; ++k) {
        const Panel& P = A.p[k];
        char t[256];
        std::snprintf(t, sizeof t,
                      "(%s) strain %s:  black %.1f%%\\ncluster of a black grain: mean %.1f (random %.1f), largest %zu",
                      kPanels[k].key, kPanels[k].label, 100 * P.fraction, P.cl.weighted_mean_size,
                      P.null.weighted_mean_size, P.cl.largest);
        lab << "title_" << kPanels[k].key << " = \"" << t << "\"\n";
      }
      const auto& ab = A.ov[0][1];
      const auto& ad = A.ov[0][3];
      const auto& ac = A.ov[0][2];
      char t[512];
      std::snprintf(t, sizeof t,
                    "black in both, vs chance |A||B|/N:  (a,b) %zu = %.2f× chance (z = %.1f)    (a,c) %zu = %.2f× (z = %.1f)"
                    "    (a,d) %zu = %.2f× (z = %.1f)",
                    ab.both, ab.ratio, ab.z, ac.both, ac.ratio, ac.z, ad.both, ad.ratio, ad.z);
      lab << "overlap_line = \"" << t << "\"\n";
      std::snprintf(t, sizeof t,
                    "N = %zu, ν = %.2f, μ = %g, steady state at strain %.2f;  black: %s > %.3g, exceeded by %.0f%% of "
                    "the values of a, b, d;  cluster links: gap < %.2g ⟨D⟩",
                    N, pt.nu, pt.shear.mu, sn.strain, st.per_neighbour ? "D²/n" : "D²", A.d2_ref,
                    100 * st.black_fraction, st.link_gap);
      lab << "info_line = \"" << t << "\"\n";
      lab << "trusted = " << (distrust.empty() ? 1 : 0) << "\n";
      if (!lab) throw Error("cannot write labels.gp");
    }
    {
      // Summary table: one row per panel.
      std::vector<double> idx, frac, nblack, ncl, mean_cl, wmean_cl, largest, null_w, null_w_sd, null_mean, single;
      for (int k = 0; k < 4; ++k) {
        const Panel& P = A.p[k];
        idx.push_back(k);
        frac.push_back(P.fraction);
        nblack.push_back(static_cast<double>(P.cl.members));
        ncl.push_back(static_cast<double>(P.cl.sizes.size()));
        mean_cl.push_back(P.cl.mean_size);
        wmean_cl.push_back(P.cl.weighted_mean_size);
        largest.push_back(static_cast<double>(P.cl.largest));
        null_w.push_back(P.null.weighted_mean_size);
        null_w_sd.push_back(P.null.weighted_mean_size_sd);
        null_mean.push_back(P.null.mean_size);
        single.push_back(static_cast<double>(P.cl.singletons));
      }
      io::write_table(out.file("summary.dat"),
                      {"panel", "fraction_black", "n_black", "clusters", "mean_size", "weighted_mean_size", "largest",
                       "singletons", "null_mean_size", "null_weighted_mean_size", "null_weighted_mean_size_sd"},
                      {idx, frac, nblack, ncl, mean_cl, wmean_cl, largest, single, null_mean, null_w, null_w_sd}, hdr);
    }

    // ---- HDF5
    io::H5Writer h5(out.file("fig12_stzfs.h5"));
    io::write_provenance(h5, out.provenance());
    app::write_shear_point(h5, "/point", r);
    const std::string G = "/stzfs";
    h5.attr(G, "snapshot_strain", sn.strain);
    h5.attr(G, "L", L);
    h5.attr(G, "offset", sn.cell.offset());
    h5.attr(G, "N", static_cast<std::int64_t>(N));
    h5.attr(G, "cutoff", st.cutoff);
    h5.attr(G, "normalisation", st.per_neighbour ? "D2 / neighbours (threshold on it)"
                                                 : "D2 = sum over neighbours (paper's definition; threshold on it)");
    h5.attr(G, "black_fraction_pooled", st.black_fraction);
    h5.attr(G, "D2_ref", A.d2_ref);
    h5.attr(G, "threshold_rule",
            "D2_ref midway between the K-th and (K+1)-th largest of the 3N values pooled over panels a, b, d "
            "(strain interval 0.05), K = round(black_fraction * 3N); black: D2 > D2_ref in every panel, c included");
    h5.attr(G, "link_gap_over_D", st.link_gap);
    h5.attr(G, "cluster_rule", "black grains linked if |d| - r_i - r_j < link_gap <D> in the panel's earlier configuration");
    h5.attr(G, "null_trials", static_cast<std::int64_t>(st.null_trials));
    h5.attr(G, "trusted", static_cast<std::int64_t>(distrust.empty()));
    h5.attr(G, "distrust_reason", distrust);
    h5.attr(G, "run_steps", static_cast<std::int64_t>(R.steps));
    h5.attr(G, "run_capped_steps", static_cast<std::int64_t>(R.capped));
    h5.attr(G, "run_max_overlap_over_D", R.worst_overlap);
    h5.attr(G, "reverse_shear", "forward run of the mirrored configuration (x -> -x, vx -> -vx, w -> -w, offset -> -offset), mirrored back");
    auto write_panel_stats = [&](const std::string& g, const Panel& P) {
      h5.attr(g, "fraction_black", P.fraction);
      h5.attr(g, "n_black", static_cast<std::int64_t>(P.cl.members));
      h5.attr(g, "clusters", static_cast<std::int64_t>(P.cl.sizes.size()));
      h5.attr(g, "cluster_mean_size", P.cl.mean_size);
      h5.attr(g, "cluster_weighted_mean_size", P.cl.weighted_mean_size);
      h5.attr(g, "cluster_largest", static_cast<std::int64_t>(P.cl.largest));
      h5.attr(g, "cluster_singletons", static_cast<std::int64_t>(P.cl.singletons));
      h5.attr(g, "null_mean_size", P.null.mean_size);
      h5.attr(g, "null_mean_size_sd", P.null.mean_size_sd);
      h5.attr(g, "null_weighted_mean_size", P.null.weighted_mean_size);
      h5.attr(g, "null_weighted_mean_size_sd", P.null.weighted_mean_size_sd);
      h5.attr(g, "null_largest", P.null.largest);
      h5.attr(g, "null_largest_sd", P.null.largest_sd);
      double med = 0;
      {
        std::vector<double> v = P.d2.d2;
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        med = v[v.size() / 2];
      }
      h5.attr(g, "D2_median", med);
      h5.attr(g, "D2_mean", mean_of(P.d2.d2));
    };
    for (int k = 0; k < 4; ++k) {
      const Panel& P = A.p[k];
      const std::string g = G + "/" + kPanels[k].key;
      h5.attr(g, "strain_from", kPanels[k].from);
      h5.attr(g, "strain_to", kPanels[k].to);
      write_panel_stats(g, P);
      h5.dataset(g + "/x", P.earlier->g.x, "length, earlier configuration");
      h5.dataset(g + "/y", P.earlier->g.y, "length, earlier configuration");
      h5.dataset(g + "/r", P.earlier->g.r, "length");
      h5.dataset(g + "/id", std::vector<std::int64_t>(P.earlier->g.id.begin(), P.earlier->g.id.end()));
      h5.dataset(g + "/D2", P.d2.d2, "length^2, sum over neighbours");
      h5.dataset(g + "/D2_per_neighbour", P.d2.d2_per_neighbour, "length^2");
      h5.dataset(g + "/neighbours", std::vector<std::int64_t>(P.d2.neighbours.begin(), P.d2.neighbours.end()));
      h5.dataset(g + "/local_shear_Jxy", P.d2.jxy, "dimensionless");
      h5.dataset(g + "/black", std::vector<std::int64_t>(P.black.begin(), P.black.end()));
      h5.dataset(g + "/cluster", std::vector<std::int64_t>(P.cl.label.begin(), P.cl.label.end()), "-1: not black");
      const auto hist = P.cl.histogram();
      h5.dataset(g + "/cluster_size_histogram", std::vector<std::int64_t>(hist.begin(), hist.end()),
                 "entry s: number of clusters of s grains");
    }
    auto write_overlap = [&](const std::string& g, const measure::SetOverlap& ov, double rho,
                             const measure::SetOverlap& own) {
      h5.attr(g, "own_quantile_both", static_cast<std::int64_t>(own.both));
      h5.attr(g, "own_quantile_ratio", own.ratio);
      h5.attr(g, "own_quantile_z", own.z);
      h5.attr(g, "own_quantile_p_upper", own.p_upper);
      h5.attr(g, "both", static_cast<std::int64_t>(ov.both));
      h5.attr(g, "n_first", static_cast<std::int64_t>(ov.a));
      h5.attr(g, "n_second", static_cast<std::int64_t>(ov.b));
      h5.attr(g, "expected", ov.expected);
      h5.attr(g, "ratio", ov.ratio);
      h5.attr(g, "sd", ov.sd);
      h5.attr(g, "z", ov.z);
      h5.attr(g, "p_upper", ov.p_upper);
      h5.attr(g, "p_lower", ov.p_lower);
      h5.attr(g, "jaccard", ov.jaccard);
      h5.attr(g, "spearman_D2", rho);
    };
    for (const auto& pr : kPairs)
      write_overlap(G + "/overlap/" + pair_name(pr[0], pr[1]), A.ov[pr[0]][pr[1]], A.spearman[pr[0]][pr[1]],
                    A.own[pr[0]][pr[1]]);
    h5.attr(G + "/overlap", "null", "hypergeometric: |B| grains drawn at random among N of which |A| are black");
    h5.attr(G + "/overlap", "own_quantile",
            "the same with each panel thresholded at its own top black_fraction (equal sizes): locations only");

    // Sensitivity of the overlaps to the pooled black fraction (drawn snapshot).
    {
      const std::vector<double> fr = {0.05, 0.10, 0.15, 0.20, 0.30};
      std::vector<double> cols[6][2];
      std::vector<double> fpan[4];
      for (double f : fr) {
        Settings s2 = st;
        s2.black_fraction = f;
        s2.null_trials = 2;
        const Analysis a2 = analyse(R, s2, 1);
        for (int q = 0; q < 6; ++q) {
          cols[q][0].push_back(a2.ov[kPairs[q][0]][kPairs[q][1]].ratio);
          cols[q][1].push_back(a2.ov[kPairs[q][0]][kPairs[q][1]].z);
        }
        for (int k = 0; k < 4; ++k) fpan[k].push_back(a2.p[k].fraction);
        if (!common.quiet)
          std::fprintf(stderr, "  sensitivity: pooled %.2f -> fractions %.3f %.3f %.3f %.3f; (a,b) %.2f z %.1f; (a,d) %.2f z %.1f\n",
                       f, a2.p[0].fraction, a2.p[1].fraction, a2.p[2].fraction, a2.p[3].fraction, a2.ov[0][1].ratio,
                       a2.ov[0][1].z, a2.ov[0][3].ratio, a2.ov[0][3].z);
      }
      h5.dataset(G + "/sensitivity/black_fraction_pooled", fr);
      for (int k = 0; k < 4; ++k) h5.dataset(G + "/sensitivity/fraction_" + std::string(kPanels[k].key), fpan[k]);
      for (int q = 0; q < 6; ++q) {
        const std::string nm = pair_name(kPairs[q][0], kPairs[q][1]);
        h5.dataset(G + "/sensitivity/ratio_" + nm, cols[q][0]);
        h5.dataset(G + "/sensitivity/z_" + nm, cols[q][1]);
      }
      // The other normalisation at the chosen fraction.
      Settings s3 = st;
      s3.per_neighbour = !st.per_neighbour;
      s3.null_trials = 2;
      const Analysis a3 = analyse(R, s3, 1);
      const std::string g3 = G + "/sensitivity/other_normalisation";
      h5.attr(g3, "per_neighbour", static_cast<std::int64_t>(s3.per_neighbour));
      for (int k = 0; k < 4; ++k) h5.attr(g3, std::string("fraction_") + kPanels[k].key, a3.p[k].fraction);
      for (const auto& pr : kPairs) {
        h5.attr(g3, "ratio_" + pair_name(pr[0], pr[1]), a3.ov[pr[0]][pr[1]].ratio);
        h5.attr(g3, "z_" + pair_name(pr[0], pr[1]), a3.ov[pr[0]][pr[1]].z);
      }
      std::size_t same[4] = {};
      for (int k = 0; k < 4; ++k)
        for (std::size_t i = 0; i < N; ++i) same[k] += a3.p[k].black[i] && A.p[k].black[i];
      for (int k = 0; k < 4; ++k)
        h5.attr(g3, std::string("common_black_") + kPanels[k].key, static_cast<std::int64_t>(same[k]));
    }

    // Ensemble over the point's snapshots, and the variant with the other start velocities.
    {
      std::vector<double> sstrain;
      for (const auto& sn2 : r.snapshots) sstrain.push_back(sn2.strain);
      write_ensemble(h5, G + "/ensemble", runs, an, sstrain);
      const std::string gv = G + "/variant_" + std::string(zero_v ? "keep" : "zero") + "_velocities";
      h5.attr(gv, "what", zero_v ? "the same analysis with the runs started from the snapshots' velocities"
                                 : "the same analysis with the runs started from the positions only, v~ = w~ = 0");
      write_ensemble(h5, gv, vruns, van, sstrain);
      for (int k = 0; k < 4; ++k) h5.attr(gv, std::string("drawn_fraction_") + kPanels[k].key, van.back().p[k].fraction);
      for (const auto& pr : kPairs) {
        h5.attr(gv, "drawn_ratio_" + pair_name(pr[0], pr[1]), van.back().ov[pr[0]][pr[1]].ratio);
        h5.attr(gv, "drawn_z_" + pair_name(pr[0], pr[1]), van.back().ov[pr[0]][pr[1]].z);
      }
      // Ballistic map: D^2 of the snapshot's own velocities, r -> r + v~ dt over strain 0.05.
      const std::string gb = G + "/ballistic";
      h5.attr(gb, "what", "D2 of s0 -> s0 + v~ * 0.05/gamma_dot (no contacts), per snapshot; its top black_fraction set "
                          "compared with the black sets of the kept-velocity runs (a, b, d)");
      const auto& keep_an = zero_v ? van : an;
      std::vector<double> bz[3], br[3], brho[3];
      for (std::size_t k = 0; k < keep_an.size(); ++k) {
        const Ballistic bl = ballistic(r.snapshots[k].grains, r.snapshots[k].cell, 0.05 / pt.shear.gamma_dot, st,
                                       keep_an[k]);
        for (int q = 0; q < 3; ++q) {
          bz[q].push_back(bl.ov[q].z);
          br[q].push_back(bl.ov[q].ratio);
          brho[q].push_back(bl.rho[q]);
        }
      }
      const char* names[3] = {"a", "b", "d"};
      for (int q = 0; q < 3; ++q) {
        h5.dataset(gb + "/ratio_" + names[q], br[q]);
        h5.dataset(gb + "/z_" + names[q], bz[q]);
        h5.dataset(gb + "/spearman_" + names[q], brho[q]);
        h5.attr(gb, std::string("ratio_") + names[q] + "_mean", mean_of(br[q]));
        h5.attr(gb, std::string("z_") + names[q] + "_mean", mean_of(bz[q]));
        h5.attr(gb, std::string("spearman_") + names[q] + "_mean", mean_of(brho[q]));
        ballistic_summary[q] = {mean_of(br[q]), sd_of(br[q]), mean_of(bz[q]), mean_of(brho[q])};
      }
    }
    if (have_control) {
      const std::string gc = G + "/control";
      h5.attr(gc, "gamma_dot", control_gd);
      h5.attr(gc, "what", "the runs of the drawn snapshot repeated at this gamma_dot (velocities scaled): the same trajectory in exact arithmetic");
      for (int k = 0; k < 4; ++k) {
        const std::string p = kPanels[k].key;
        h5.attr(gc, "black_flips_" + p, static_cast<std::int64_t>(flips[k]));
        h5.attr(gc, "D2_max_rel_diff_" + p, d2_reldiff[k]);
        h5.attr(gc, "fraction_" + p, C.p[k].fraction);
      }
      for (const auto& pr : kPairs) {
        h5.attr(gc, "ratio_" + pair_name(pr[0], pr[1]), C.ov[pr[0]][pr[1]].ratio);
        h5.attr(gc, "z_" + pair_name(pr[0], pr[1]), C.ov[pr[0]][pr[1]].z);
      }
    }
    h5.commit();

    if (!common.quiet) {
      std::fprintf(stderr, "%s\n", app::summarize(r).c_str());
      std::fprintf(stderr, "fig12: snapshot strain %g, N %zu, D2_ref %.4g (%s, pooled %.0f%%), runs %.2fs x %zu, capped %ld, overlap %.2g<D>\n",
                   sn.strain, N, A.d2_ref, st.per_neighbour ? "D2/n" : "D2", 100 * st.black_fraction, R.seconds, ns,
                   R.capped, R.worst_overlap);
      for (int k = 0; k < 4; ++k) {
        const Panel& P = A.p[k];
        std::fprintf(stderr,
                     "  (%s) %-10s black %5.1f%% (%zu)  clusters %zu  mean %.2f  weighted %.2f (random %.2f +- %.2f)  "
                     "largest %zu (random %.1f)  median D2 %.3g\n",
                     kPanels[k].key, kPanels[k].label, 100 * P.fraction, P.cl.members, P.cl.sizes.size(),
                     P.cl.mean_size, P.cl.weighted_mean_size, P.null.weighted_mean_size, P.null.weighted_mean_size_sd,
                     P.cl.largest, P.null.largest, [&] {
                       std::vector<double> v = P.d2.d2;
                       std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
                       return v[v.size() / 2];
                     }());
      }
      for (const auto& pr : kPairs) {
        const auto& ov = A.ov[pr[0]][pr[1]];
        std::fprintf(stderr, "  overlap (%s,%s): %zu of %zu,%zu; chance %.1f; ratio %.2f; z %.2f; p_up %.2g p_low %.2g; spearman %.3f\n",
                     kPanels[pr[0]].key, kPanels[pr[1]].key, ov.both, ov.a, ov.b, ov.expected, ov.ratio, ov.z, ov.p_upper,
                     ov.p_lower, A.spearman[pr[0]][pr[1]]);
      }
      print_ensemble(an, zero_v ? "ensemble, start velocities zero" : "ensemble, start velocities kept");
      print_ensemble(van, zero_v ? "variant: start velocities kept" : "variant: start velocities zero");
      {
        const auto& va = van.back();
        std::fprintf(stderr, "  variant, drawn snapshot: fractions %.3f %.3f %.3f %.3f; (a,b) %.2f z %.2f; (a,d) %.2f z %.2f\n",
                     va.p[0].fraction, va.p[1].fraction, va.p[2].fraction, va.p[3].fraction, va.ov[0][1].ratio,
                     va.ov[0][1].z, va.ov[0][3].ratio, va.ov[0][3].z);
      }
      const char* bn[3] = {"a", "b", "d"};
      for (int q = 0; q < 3; ++q)
        std::fprintf(stderr, "  ballistic map vs (%s, kept velocities): ratio %.2f +- %.2f  z %.2f  spearman %.3f\n", bn[q],
                     ballistic_summary[q].ratio, ballistic_summary[q].ratio_sd, ballistic_summary[q].z,
                     ballistic_summary[q].rho);
      if (have_control) {
        std::fprintf(stderr, "  control gamma_dot %g: flips", control_gd);
        for (int k = 0; k < 4; ++k) std::fprintf(stderr, " %s:%zu", kPanels[k].key, flips[k]);
        std::fprintf(stderr, "  max D2 rel diff");
        for (int k = 0; k < 4; ++k) std::fprintf(stderr, " %s:%.2g", kPanels[k].key, d2_reldiff[k]);
        std::fprintf(stderr, "\n");
      }
    }
    // ---- golden: the drawn snapshot's fractions and overlap ratios.
    // Deterministic given the cached configuration: only round-off,
    // amplified over strain <= 0.15, can move them, and it moves a black set
    // only if it carries a D^2 across the reference value. The control run
    // (same trajectory in exact arithmetic at another gamma_dot) measures the
    // round-off on D^2; the margin is the closest any D^2 lies to the
    // reference. With no flips in the control and a margin far above the
    // measured change, the counts are exact: the tolerance is below one
    // grain (0.5/N for a fraction; 0.4 of the smallest one-grain step of an
    // overlap ratio |AnB| N/(|A||B|), about ratio/(max(|A|,|B|)+1)). If the
    // control flipped grains, the tolerance covers those flips. For scale,
    // the snapshot-to-snapshot SD (a statistical tolerance) is quoted too.
    std::size_t max_flips = 0;
    double max_reldiff = 0, margin = 1e300;
    for (int k = 0; k < 4; ++k) {
      max_flips = std::max(max_flips, flips[k]);
      max_reldiff = std::max(max_reldiff, d2_reldiff[k]);
      const auto& v = st.per_neighbour ? A.p[k].d2.d2_per_neighbour : A.p[k].d2.d2;
      for (double x : v) margin = std::min(margin, std::abs(x / A.d2_ref - 1));
    }
    const bool exact_counts = have_control && max_flips == 0 && margin > 1e3 * max_reldiff;
    char why[480];
    for (int k = 0; k < 4; ++k) {
      std::vector<double> f;
      for (const auto& a : an) f.push_back(a.p[k].fraction);
      const double tol = exact_counts ? 0.5 / static_cast<double>(N) : (0.5 + static_cast<double>(max_flips)) / static_cast<double>(N);
      std::snprintf(why, sizeof why,
                    "exact trajectory, strain %.2f from the cached snapshot; tol %s; control at gamma_dot %g: %zu flips, "
                    "max D2 rel change %.1e vs margin %.1e of the closest D2 to the reference (SD over %zu snapshots %.3g)",
                    std::abs(kPanels[k].to), exact_counts ? "0.5/N (exact count)" : "flips + 0.5 grains", control_gd,
                    flips[k], d2_reldiff[k], margin, ns, sd_of(f));
      out.golden(std::string("fraction_black_") + kPanels[k].key, A.p[k].fraction, 0.0, tol, why);
    }
    for (const auto& pr : {kPairs[0], kPairs[2]}) {
      const auto& ov = A.ov[pr[0]][pr[1]];
      std::vector<double> rr;
      for (const auto& a : an) rr.push_back(a.ov[pr[0]][pr[1]].ratio);
      const double tol =
          exact_counts ? 0.4 * ov.ratio / (static_cast<double>(std::max(ov.a, ov.b)) + 1.0)
                       : ov.ratio * (0.5 + static_cast<double>(max_flips)) *
                             (1.0 / std::max<double>(1, ov.both) + 1.0 / std::max<double>(1, ov.a) + 1.0 / std::max<double>(1, ov.b));
      std::snprintf(why, sizeof why,
                    "exact trajectory; |AnB|=%zu |A|=%zu |B|=%zu; tol %s (control: %zu flips, margin %.1e vs round-off "
                    "%.1e); SD over %zu snapshots %.3g",
                    ov.both, ov.a, ov.b, exact_counts ? "0.4 of a one-grain step (exact counts)" : "the control's flips",
                    max_flips, margin, max_reldiff, ns, sd_of(rr));
      out.golden("overlap_ratio_" + pair_name(pr[0], pr[1]), ov.ratio, 0.0, tol, why);
    }

    return out.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  });
}
