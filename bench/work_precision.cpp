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
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "cli/output_dir.hpp"
#include "study/shear_options.hpp"
#include "run/shear_point.hpp"
#include "base/cpu_clock.hpp"
#include "base/error.hpp"
#include "io/provenance.hpp"
#include "measure/work_precision.hpp"
#include "precision_grid.hpp"

using namespace cdrheo;

namespace {

const std::vector<app::Quantity> kQuantities = {
    {"p_over_gd2", "p/gd2"}, {"sigma_over_p", "sigma/p"}, {"T_over_gd2", "T/gd2"}};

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

struct Options {
  app::ShearPoint pt;
  std::string name = "shear", dstrain_list = "1e-4,1e-3,1e-2", tol_list = "1e-2,1e-4,1e-7";
  double warmup = 1.5, ref_strain = 0, short_strain = 0.05, row = 0.01, target = 5e-3;
};

// The reference (run over --ref-strain) and every cell of the grid, the
// reference among them as a copy.
struct Runs {
  app::ShearPointResult warm;  // the warm-up to the shared start
  Cell ref;
  std::vector<Cell> cells;
};

void add_options(app::Cli& cli, Options& o) {
  cli.common().out = "bench/results";
  app::ShearPoint& pt = o.pt;
  pt.energy = false;
  add_shear_options(cli, pt);
  cli.on_preset([&pt](app::CommonOptions&) {
    pt.n = 2500;
    pt.strain = 3.0;
    pt.avg_from = 0.5;
  });
  cli.add_string("--case", o.name, "case name: results in work_precision_<case>.txt");
  cli.add_string("--dstrains", o.dstrain_list, "comma-separated time steps dt*gd of the grid");
  cli.add_string("--tols", o.tol_list, "comma-separated solver tolerances of the grid");
  cli.add_positive("--warmup", o.warmup, "strain of the shared warm-up run (at --dstrain, --tol) to a steady state",
                   "strain");
  cli.add_nonneg("--ref-strain", o.ref_strain, "strain of the reference run (0: twice --strain)", "strain");
  cli.add_positive("--short", o.short_strain, "window of the deterministic short-strain difference", "strain");
  cli.add_positive("--row", o.row, "strain per series row, the same for every dt", "strain");
  cli.add_positive("--target", o.target, "largest short-strain relative error the recommendation accepts",
                   "dimensionless");
}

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

// The shared start: a steady configuration at the preset's dt and tol.
app::ShearPointResult warm_up(const Options& o, bool quiet) {
  app::ShearPoint warm = o.pt;
  warm.strain = o.warmup;
  warm.avg_from = 0.5 * o.warmup;
  warm.snapshots = 1;
  return app::run_shear_point(warm, o.name + " warm-up", quiet);
}

// One cell over `strain` from the shared start.
Cell run_cell(const Options& o, const app::RunControl& ctl, bool quiet, double h, double tol, double strain) {
  Cell c;
  c.dstrain = h;
  c.tol = tol;
  app::ShearPoint q = o.pt;
  q.shear.dstrain = h;
  q.shear.tol = tol;
  q.strain = strain;
  q.sample_every = steps_per_row(h, o.row);
  char label[96];
  std::snprintf(label, sizeof label, "%s h=%g tol=%g", o.name.c_str(), h, tol);
  c.r = app::run_shear_point(q, label, quiet, ctl);
  row_invariants(c);
  return c;
}

Runs run_all(const Options& o, const app::PrecisionGrid& grid, bool quiet) {
  Runs runs;
  runs.warm = warm_up(o, quiet);
  const app::Snapshot start = runs.warm.snapshots.back();
  app::RunControl ctl;
  ctl.start = &start;
  runs.ref = run_cell(o, ctl, quiet, grid.step_ref, grid.tol_ref, o.ref_strain);
  runs.cells = app::run_grid(grid, [&](double h, double tol) {
    // the reference itself: error zero by definition
    return grid.is_ref(h, tol) ? runs.ref : run_cell(o, ctl, quiet, h, tol, o.pt.strain);
  });
  return runs;
}

// Each cell against the reference: its steady deviations and its relative
// difference over the first `short_strain` from the identical start.
void compare(std::vector<Cell>& cells, const Cell& ref, double short_strain) {
  for (Cell& c : cells) {
    c.dev = app::deviations(c.r.steady, ref.r.steady, kQuantities);
    for (std::size_t q = 0; q < kQuantities.size(); ++q) {
      const double a = measure::window_mean(c.r.series.strain, rows_of(c, q), 0.0, short_strain + 1e-9);
      const double b = measure::window_mean(ref.r.series.strain, rows_of(ref, q), 0.0, short_strain + 1e-9);
      c.short_rel.push_back((a - b) / b);
      c.short_err = std::max(c.short_err, std::abs(c.short_rel.back()));
    }
    c.worst = measure::worst_of(c.dev);
  }
}

double cpu_per_strain(const Cell& c) { return c.r.cpu_seconds / c.r.point.strain; }

// Pareto fronts on CPU seconds per strain (the reference cell excluded: its
// error is zero by construction): per quantity, of the worst steady
// deviation, of the short-strain error.
std::vector<std::vector<bool>> pareto_fronts(const std::vector<Cell>& cells, const app::PrecisionGrid& grid) {
  auto front = [&](auto error_of) {
    return app::pareto_front_of(
        cells, [&](const Cell& c) { return grid.is_ref(c.dstrain, c.tol); }, cpu_per_strain, error_of);
  };
  std::vector<std::vector<bool>> fronts;
  for (std::size_t q = 0; q < kQuantities.size(); ++q)
    fronts.push_back(front([q](const Cell& c) { return std::abs(c.dev[q].rel); }));
  fronts.push_back(front([](const Cell& c) { return c.worst.err; }));
  fronts.push_back(front([](const Cell& c) { return c.short_err; }));
  return fronts;
}

// Recommendation by a stated rule: the cheapest trusted cell whose steady
// values agree with the reference within noise (|z| < 2 for all three)
// and whose short-strain error is below the target.
const Cell* recommend(const std::vector<Cell>& cells, const app::PrecisionGrid& grid, double target) {
  const Cell* best = nullptr;
  for (const Cell& c : cells) {
    const bool is_ref = grid.is_ref(c.dstrain, c.tol);
    if (is_ref || !app::distrust_reason(c.r).empty() || c.worst.max_abs_z >= 2 || c.short_err >= target) continue;
    if (!best || cpu_per_strain(c) < cpu_per_strain(*best)) best = &c;
  }
  return best;
}

void write_header(std::ostream& f, const Options& o, const app::PrecisionGrid& grid, const Runs& runs) {
  const app::ShearPoint& pt = o.pt;
  f << "# cdrheo work-precision benchmark '" << o.name << "', code " << io::code_version() << "\n"
    << "# N=" << pt.n << " nu=" << pt.nu << " mu=" << pt.shear.mu << " relax=" << pt.shear.relax
    << " max_sweeps=" << pt.shear.max_sweeps << " threads=" << pt.shear.threads << " seed=" << pt.seed << "\n"
    << "# start: warm-up of strain " << o.warmup << " at dt*gd=" << pt.shear.dstrain << " tol=" << pt.shear.tol
    << " (cpu " << runs.warm.cpu_seconds << " s); every cell runs strain " << pt.strain << " from it, steady window ["
    << pt.avg_from << ", " << pt.strain << "]; reference dt*gd=" << grid.step_ref << " tol=" << grid.tol_ref
    << " over strain " << o.ref_strain << " (window [" << pt.avg_from << ", " << o.ref_strain << "])\n"
    << "# reference: ";
  app::write_values(f, runs.ref.r.steady, kQuantities);
  f << "\n"
    << "# rel_* = (cell - ref)/ref of the steady mean, se_* its standard error, z_* = diff/sqrt(se^2+se_ref^2);\n"
    << "# short_* = the same relative difference of the means over the first " << o.short_strain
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
}

void write_row(std::ostream& f, const Cell& c, bool is_ref, const std::vector<std::vector<bool>>& fronts,
               std::size_t i) {
  app::Row row;
  row.add("%g %g %.4g %.4g %.4g %.4g %.4g %.4g %d", c.dstrain, c.tol, c.r.wall_seconds / c.r.point.strain,
          cpu_per_strain(c), c.sweeps, c.r.capped_fraction, c.r.mean_overlap_over_D, c.r.max_overlap_over_D,
          app::distrust_reason(c.r).empty() ? 1 : 0);
  for (std::size_t q = 0; q < kQuantities.size(); ++q) {
    row.add_quantity(c.r.steady.at(kQuantities[q].key), c.dev[q]);
    row.add(" %.4g", c.short_rel[q]);
  }
  row.add(" %.4g %.3g %.4g %d %d %d %d %d %d", c.worst.err, c.worst.err_se, c.short_err, int(fronts[0][i]),
          int(fronts[1][i]), int(fronts[2][i]), int(fronts[3][i]), int(fronts[4][i]), int(is_ref));
  f << row.text << "\n";
}

// DIR/work_precision_<case>.txt: the header, one row per cell, the recommendation.
void write_table(const std::string& out, const Options& o, const app::PrecisionGrid& grid, const Runs& runs,
                 double cpu_start) {
  const auto fronts = pareto_fronts(runs.cells, grid);
  const Cell* best = recommend(runs.cells, grid, o.target);
  std::ofstream f = app::open_table(out);
  write_header(f, o, grid, runs);
  app::write_blocks(f, runs.cells,
                    [&](std::size_t i, const Cell& c) { write_row(f, c, grid.is_ref(c.dstrain, c.tol), fronts, i); });
  f << "\n\n# recommended (cheapest trusted cell with all |z| < 2 and short_err < " << o.target << "): ";
  if (best)
    f << "dstrain=" << best->dstrain << " tol=" << best->tol << " cpu_s_per_strain=" << cpu_per_strain(*best) << "\n";
  else
    f << "none\n";
  f << "# total CPU of this case: " << process_cpu_seconds() - cpu_start << " s\n";
  app::check_written(f, out);
}

// Divergence from the reference, row by row, over the common strain.
void write_divergence(const std::string& div_out, double row, const Runs& runs) {
  std::ofstream d = app::open_table(div_out);
  const Cell& ref = runs.ref;
  const double p_ref = ref.r.steady.at("p_over_gd2").mean;
  d << "# |p/gd2 - p_ref/gd2| / <p_ref/gd2>, row by row (rows of " << row
    << " strain) from the identical start: how long the cells stay with the reference\n# strain";
  for (const Cell& c : runs.cells) d << " h" << c.dstrain << "_tol" << c.tol;
  d << "\n";
  std::size_t rows = ref.p_gd2.size();
  for (const Cell& c : runs.cells) rows = std::min(rows, c.p_gd2.size());
  for (std::size_t k = 0; k < rows; ++k) {
    d << ref.r.series.strain[k];
    for (const Cell& c : runs.cells) d << " " << std::abs(c.p_gd2[k] - ref.p_gd2[k]) / p_ref;
    d << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("work_precision", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    Options o;
    add_options(cli, o);
    cli.parse();
    app::finish_shear_options(common, o.pt);
    const double cpu_start = process_cpu_seconds();
    const auto grid = app::precision_grid(o.dstrain_list, "--dstrains", o.tol_list, "--tols");
    if (o.ref_strain == 0) o.ref_strain = 2 * o.pt.strain;
    if (o.short_strain > o.pt.strain) throw Error("--short must not exceed --strain");
    const auto dir = app::prepare_output_dir(common.out, "bench");
    const std::string out = (dir / ("work_precision_" + o.name + ".txt")).string();
    const std::string div_out = (dir / ("work_precision_" + o.name + "_divergence.txt")).string();

    Runs runs = run_all(o, grid, common.quiet);
    compare(runs.cells, runs.ref, o.short_strain);
    write_table(out, o, grid, runs, cpu_start);
    write_divergence(div_out, o.row, runs);
    std::printf("work_precision %s: %zu cells, results in %s; total CPU %.0f s\n", o.name.c_str(), runs.cells.size(),
                out.c_str(), process_cpu_seconds() - cpu_start);
    return 0;
  });
}
