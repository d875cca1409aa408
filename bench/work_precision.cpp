// Work-precision benchmark of simple shear: a grid of time step (dt*gd) x
// solver tolerance, every cell run from the same steady configuration, its
// cost (wall and CPU seconds per unit strain, sweeps, cap hits, overlaps)
// against its error on the steady <p/gd^2>, <sigma/p>, <T/gd^2> relative to
// a tight reference run (smallest dt, tightest tolerance).
//
// Two error measures, because runs diverge chaotically:
//  - steady: block-averaged means over [avg-from, strain] with error bars,
//    z = diff / sqrt(se^2 + se_ref^2) tells a bias (large |z|) from noise;
//  - short: means over the first --short strain from the identical start,
//    before the trajectories have decorrelated: a nearly noise-free measure
//    of the integrator's bias (the divergence table shows how long the
//    trajectories stay together).
// Rows of every series are --row strain wide for every dt, so they align.
//
// Writes DIR/work_precision_<case>.txt (one line per cell, blocks of equal
// tol separated by two blank lines for gnuplot's `index`) and
// DIR/work_precision_<case>_divergence.txt (row-wise |p - p_ref| / <p_ref>).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "cli/number_list.hpp"
#include "cli/output_dir.hpp"
#include "study/shear_options.hpp"
#include "run/shear_point.hpp"
#include "base/cpu_clock.hpp"
#include "base/error.hpp"
#include "io/provenance.hpp"
#include "measure/work_precision.hpp"

using namespace cdrheo;

namespace {

const std::vector<std::string> kQuantities = {"p_over_gd2", "sigma_over_p", "T_over_gd2"};

struct Cell {
  double dstrain = 0, tol = 0;
  app::ShearPointResult r;
  double sweeps = 0;                  // mean sweeps per step over the whole run
  std::vector<double> p_gd2, s_p, T_gd2;  // row invariants
  std::vector<measure::Deviation> dev;  // steady, per quantity
  std::vector<double> short_rel;        // short-window relative difference, per quantity
  measure::Worst worst;                 // of the steady deviations
  double short_err = 0;                 // largest |short_rel|
};

void row_invariants(Cell& c) {
  const auto& s = c.r.series;
  const double gd2 = c.r.point.shear.gamma_dot * c.r.point.shear.gamma_dot;
  for (std::size_t k = 0; k < s.rows(); ++k) {
    c.p_gd2.push_back(s.p[k] / gd2);
    c.s_p.push_back(s.sigma[k] / s.p[k]);
    c.T_gd2.push_back(s.T[k] / gd2);
  }
  double sw = 0;
  for (double v : s.sweeps_mean) sw += v;
  c.sweeps = s.rows() ? sw / static_cast<double>(s.rows()) : 0.0;
}

const std::vector<double>& rows_of(const Cell& c, std::size_t q) {
  return q == 0 ? c.p_gd2 : q == 1 ? c.s_p : c.T_gd2;
}

int steps_per_row(double dstrain, double row) {
  const double k = row / dstrain;
  if (std::abs(k - std::round(k)) > 1e-6 * k || std::round(k) < 1)
    throw Error("--row " + std::to_string(row) + " is not a whole number of steps of dt*gd = " +
                std::to_string(dstrain) + ": choose time steps that divide it");
  return static_cast<int>(std::lround(k));
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("work_precision", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    common.out = "bench/results";
    app::ShearPoint pt;
    pt.energy = false;
    std::string name = "shear", dstrain_list = "1e-4,1e-3,1e-2", tol_list = "1e-2,1e-4,1e-7";
    double warmup = 1.5, ref_strain = 0, short_strain = 0.05, row = 0.01, target = 5e-3;
    add_shear_options(cli, pt);
    cli.on_preset([&pt](app::CommonOptions&) {
      pt.n = 2500;
      pt.strain = 3.0;
      pt.avg_from = 0.5;
    });
    cli.add_string("--case", name, "case name: results in work_precision_<case>.txt");
    cli.add_string("--dstrains", dstrain_list, "comma-separated time steps dt*gd of the grid");
    cli.add_string("--tols", tol_list, "comma-separated solver tolerances of the grid");
    cli.add_positive("--warmup", warmup, "strain of the shared warm-up run (at --dstrain, --tol) to a steady state", "strain");
    cli.add_nonneg("--ref-strain", ref_strain, "strain of the reference run (0: twice --strain)", "strain");
    cli.add_positive("--short", short_strain, "window of the deterministic short-strain difference", "strain");
    cli.add_positive("--row", row, "strain per series row, the same for every dt", "strain");
    cli.add_positive("--target", target, "largest short-strain relative error the recommendation accepts", "dimensionless");
    cli.parse();
    app::finish_shear_options(common, pt);
    const double cpu_start = process_cpu_seconds();
    const auto grid = app::parse_grid(dstrain_list, "--dstrains", tol_list, "--tols");
    const auto& dstrains = grid.steps;
    const auto& tols = grid.tols;
    if (ref_strain == 0) ref_strain = 2 * pt.strain;
    if (short_strain > pt.strain) throw Error("--short must not exceed --strain");
    const auto dir = app::prepare_output_dir(common.out, "bench");
    const std::string out = (dir / ("work_precision_" + name + ".txt")).string();
    const std::string div_out = (dir / ("work_precision_" + name + "_divergence.txt")).string();

    // The shared start: a steady configuration at the preset's dt and tol.
    app::ShearPoint warm = pt;
    warm.strain = warmup;
    warm.avg_from = 0.5 * warmup;
    warm.snapshots = 1;
    const auto warm_r = app::run_shear_point(warm, name + " warm-up", common.quiet);
    const app::Snapshot start = warm_r.snapshots.back();
    app::RunControl ctl;
    ctl.start = &start;

    auto run_cell = [&](double h, double tol, double strain) {
      Cell c;
      c.dstrain = h;
      c.tol = tol;
      app::ShearPoint q = pt;
      q.shear.dstrain = h;
      q.shear.tol = tol;
      q.strain = strain;
      q.sample_every = steps_per_row(h, row);
      char label[96];
      std::snprintf(label, sizeof label, "%s h=%g tol=%g", name.c_str(), h, tol);
      c.r = app::run_shear_point(q, label, common.quiet, ctl);
      row_invariants(c);
      return c;
    };
    const double h_ref = dstrains.front(), tol_ref = tols.back();
    const Cell ref = run_cell(h_ref, tol_ref, ref_strain);

    std::vector<Cell> cells;
    for (double tol : tols)
      for (double h : dstrains) {
        if (h == h_ref && tol == tol_ref) {
          cells.push_back(ref);  // the reference itself: error zero by definition
          continue;
        }
        cells.push_back(run_cell(h, tol, pt.strain));
      }

    for (Cell& c : cells) {
      for (std::size_t q = 0; q < kQuantities.size(); ++q) {
        const auto d = measure::deviation(c.r.steady.at(kQuantities[q]), ref.r.steady.at(kQuantities[q]));
        c.dev.push_back(d);
        const double a = measure::window_mean(c.r.series.strain, rows_of(c, q), 0.0, short_strain + 1e-9);
        const double b = measure::window_mean(ref.r.series.strain, rows_of(ref, q), 0.0, short_strain + 1e-9);
        c.short_rel.push_back((a - b) / b);
        c.short_err = std::max(c.short_err, std::abs(c.short_rel.back()));
      }
      c.worst = measure::worst_of(c.dev);
    }
    // Pareto fronts on CPU seconds per strain (the reference cell excluded:
    // its error is zero by construction).
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto front = [&](auto error_of) {
      std::vector<double> cost, err;
      for (const Cell& c : cells) {
        const bool is_ref = c.dstrain == h_ref && c.tol == tol_ref;
        cost.push_back(is_ref ? nan : c.r.cpu_seconds / c.r.point.strain);
        err.push_back(is_ref ? nan : error_of(c));
      }
      return measure::pareto_front(cost, err);
    };
    std::vector<std::vector<bool>> fronts;
    for (std::size_t q = 0; q < kQuantities.size(); ++q)
      fronts.push_back(front([q](const Cell& c) { return std::abs(c.dev[q].rel); }));
    fronts.push_back(front([](const Cell& c) { return c.worst.err; }));
    fronts.push_back(front([](const Cell& c) { return c.short_err; }));

    // Recommendation by a stated rule: the cheapest trusted cell whose steady
    // values agree with the reference within noise (|z| < 2 for all three)
    // and whose short-strain error is below the target.
    const Cell* best = nullptr;
    for (const Cell& c : cells) {
      const bool is_ref = c.dstrain == h_ref && c.tol == tol_ref;
      if (is_ref || !app::distrust_reason(c.r).empty() || c.worst.max_abs_z >= 2 || c.short_err >= target) continue;
      if (!best || c.r.cpu_seconds / c.r.point.strain < best->r.cpu_seconds / best->r.point.strain) best = &c;
    }

    std::ofstream f(out);
    if (!f) throw Error("cannot write '" + out + "'");
    f << "# cdrheo work-precision benchmark '" << name << "', code " << io::code_version() << "\n"
      << "# N=" << pt.n << " nu=" << pt.nu << " mu=" << pt.shear.mu << " relax=" << pt.shear.relax
      << " max_sweeps=" << pt.shear.max_sweeps << " threads=" << pt.shear.threads << " seed=" << pt.seed << "\n"
      << "# start: warm-up of strain " << warmup << " at dt*gd=" << pt.shear.dstrain << " tol=" << pt.shear.tol
      << " (cpu " << warm_r.cpu_seconds << " s); every cell runs strain " << pt.strain << " from it, steady window ["
      << pt.avg_from << ", " << pt.strain << "]; reference dt*gd=" << h_ref << " tol=" << tol_ref << " over strain "
      << ref_strain << " (window [" << pt.avg_from << ", " << ref_strain << "])\n"
      << "# reference: p/gd2=" << ref.r.steady.at("p_over_gd2").mean << "(" << ref.r.steady.at("p_over_gd2").error
      << ") sigma/p=" << ref.r.steady.at("sigma_over_p").mean << "(" << ref.r.steady.at("sigma_over_p").error
      << ") T/gd2=" << ref.r.steady.at("T_over_gd2").mean << "(" << ref.r.steady.at("T_over_gd2").error << ")\n"
      << "# rel_* = (cell - ref)/ref of the steady mean, se_* its standard error, z_* = diff/sqrt(se^2+se_ref^2);\n"
      << "# short_* = the same relative difference of the means over the first " << short_strain
      << " strain from the identical start; err = max |rel_*|, err_se its se; short_err = max |short_*|;\n"
      << "# pareto_*: 1 on the front of cpu_s_per_strain against that error (ref excluded); trusted: <1% capped, "
         "overlap < 1e-3 <D>\n"
      << "# wall times on a shared 2-core machine (inflated by other jobs); CPU seconds are the cost measure\n"
      << "# dstrain tol wall_s_per_strain cpu_s_per_strain sweeps_per_step capped_fraction mean_overlap_D "
         "max_overlap_D trusted"
         " p_gd2 p_gd2_se rel_p se_p z_p short_p"
         " sigma_p sigma_p_se rel_s se_s z_s short_s"
         " T_gd2 T_gd2_se rel_T se_T z_T short_T"
         " err err_se short_err pareto_p pareto_s pareto_T pareto_err pareto_short is_ref\n";
    double last_tol = cells.front().tol;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const Cell& c = cells[i];
      if (c.tol != last_tol) f << "\n\n";
      last_tol = c.tol;
      char line[1024];
      int n = std::snprintf(line, sizeof line, "%g %g %.4g %.4g %.4g %.4g %.4g %.4g %d", c.dstrain, c.tol,
                            c.r.wall_seconds / c.r.point.strain, c.r.cpu_seconds / c.r.point.strain, c.sweeps,
                            c.r.capped_fraction, c.r.mean_overlap_over_D, c.r.max_overlap_over_D,
                            app::distrust_reason(c.r).empty() ? 1 : 0);
      for (std::size_t q = 0; q < kQuantities.size(); ++q) {
        const auto& me = c.r.steady.at(kQuantities[q]);
        n += std::snprintf(line + n, sizeof line - n, " %.5g %.3g %.4g %.3g %.3g %.4g", me.mean, me.error,
                           c.dev[q].rel, c.dev[q].rel_err, c.dev[q].z, c.short_rel[q]);
      }
      const bool is_ref = c.dstrain == h_ref && c.tol == tol_ref;
      std::snprintf(line + n, sizeof line - n, " %.4g %.3g %.4g %d %d %d %d %d %d", c.worst.err, c.worst.err_se, c.short_err,
                    int(fronts[0][i]), int(fronts[1][i]), int(fronts[2][i]), int(fronts[3][i]), int(fronts[4][i]),
                    int(is_ref));
      f << line << "\n";
    }
    f << "\n\n# recommended (cheapest trusted cell with all |z| < 2 and short_err < " << target << "): ";
    if (best)
      f << "dstrain=" << best->dstrain << " tol=" << best->tol << " cpu_s_per_strain="
        << best->r.cpu_seconds / best->r.point.strain << "\n";
    else
      f << "none\n";
    f << "# total CPU of this case: " << process_cpu_seconds() - cpu_start << " s\n";
    if (!f) throw Error("failed writing '" + out + "'");

    // Divergence from the reference, row by row, over the common strain.
    std::ofstream d(div_out);
    if (!d) throw Error("cannot write '" + div_out + "'");
    const double p_ref = ref.r.steady.at("p_over_gd2").mean;
    d << "# |p/gd2 - p_ref/gd2| / <p_ref/gd2>, row by row (rows of " << row
      << " strain) from the identical start: how long the cells stay with the reference\n# strain";
    for (const Cell& c : cells) d << " h" << c.dstrain << "_tol" << c.tol;
    d << "\n";
    std::size_t rows = ref.p_gd2.size();
    for (const Cell& c : cells) rows = std::min(rows, c.p_gd2.size());
    for (std::size_t k = 0; k < rows; ++k) {
      d << ref.r.series.strain[k];
      for (const Cell& c : cells) d << " " << std::abs(c.p_gd2[k] - ref.p_gd2[k]) / p_ref;
      d << "\n";
    }
    std::printf("work_precision %s: %zu cells, results in %s; total CPU %.0f s\n", name.c_str(), cells.size(),
                out.c_str(), process_cpu_seconds() - cpu_start);
    return 0;
  });
}
