// Work-precision benchmark of the incline: a grid of time step x solver
// tolerance at the quick preset (12 deg, mu = 0), each cell a complete run
// (deposition, tilt, plateau, averaging), its cost (CPU and wall seconds per
// unit time of flow, sweeps, cap hits, overlaps) against the error of the
// bulk sigma/p, gd/sqrt(T) and nu relative to a tight reference (smallest dt,
// tightest tolerance), with z = diff / sqrt(se^2 + se_ref^2) telling a bias
// from noise (each run settles its own pile, so differences are statistical).
// Writes DIR/work_precision_incline.txt, blocks of equal tol separated by
// two blank lines (gnuplot `index`).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "study/incline_options.hpp"
#include "run/incline_point.hpp"
#include "cli/output_dir.hpp"
#include "base/cpu_clock.hpp"
#include "base/error.hpp"
#include "io/provenance.hpp"
#include "measure/work_precision.hpp"
#include "precision_grid.hpp"

using namespace cdrheo;

namespace {

const std::vector<app::Quantity> kQuantities = {
    {"sigma_over_p", "sigma/p"}, {"gd_over_sqrtT", "gd/sqrtT"}, {"nu", "nu"}};

struct Cell {
  double dt = 0, tol = 0;
  app::InclineResult r;
  double cpu_per_time = 0, wall_per_time = 0;
  std::vector<measure::Deviation> dev;
  measure::Worst worst;
  std::string failed;  // why the run gave no steady flow (e.g. the pile never came to rest)
};

struct Options {
  app::InclinePoint pt;
  std::string dt_list = "2e-3,4e-3,8e-3", tol_list = "1e-2,1e-4,1e-6";
};

void add_options(app::Cli& cli, Options& o) {
  cli.common().out = "bench/results";
  add_incline_options(cli, o.pt);
  cli.add_string("--dts", o.dt_list, "comma-separated time steps of the grid");
  cli.add_string("--tols", o.tol_list, "comma-separated solver tolerances of the grid");
}

// One complete run (deposition, tilt, plateau, averaging) at dt and tol.
Cell run_cell(const app::InclinePoint& pt, const app::PrecisionGrid& grid, bool quiet, double dt, double tol) {
  Cell c;
  c.dt = dt;
  c.tol = tol;
  app::InclinePoint q = pt;
  q.incline.dt = dt;
  q.incline.tol = tol;
  char label[96];
  std::snprintf(label, sizeof label, "incline dt=%g tol=%g", dt, tol);
  const double cpu0 = process_cpu_seconds();
  try {
    c.r = app::run_incline_point(q, label, quiet);
    app::require_steady(c.r);
  } catch (const Error& e) {
    // A cell that fails is a result (too loose a tolerance may not even
    // settle the pile); only the reference must succeed.
    if (grid.is_ref(dt, tol)) throw;
    c.failed = e.what();
    return c;
  }
  // The flow's share of the CPU, by its share of the wall time (the
  // deposition is a fixed cost, not what dt and tol trade).
  const double cpu = process_cpu_seconds() - cpu0, wall = c.r.wall_seconds + c.r.deposition_seconds;
  const double flow_time = static_cast<double>(c.r.steps) * dt;
  c.cpu_per_time = cpu * (c.r.wall_seconds / wall) / flow_time;
  c.wall_per_time = c.r.wall_seconds / flow_time;
  return c;
}

// Each cell's bulk deviations from the reference (NaN for a failed run).
void compare(std::vector<Cell>& cells, const Cell& ref) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (Cell& c : cells) {
    if (!c.failed.empty()) {
      c.dev.assign(kQuantities.size(), {nan, nan, nan});
      c.worst = {nan, nan, nan};
      continue;
    }
    c.dev = app::deviations(c.r.bulk, ref.r.bulk, kQuantities);
    c.worst = measure::worst_of(c.dev);
  }
}

void write_header(std::ostream& f, const app::InclinePoint& pt, const app::PrecisionGrid& grid, const Cell& ref) {
  f << "# cdrheo incline work-precision benchmark, code " << io::code_version() << "\n"
    << "# " << app::describe_inputs(pt) << "\n"
    << "# reference dt=" << grid.step_ref << " tol=" << grid.tol_ref << ": ";
  app::write_values(f, ref.r.bulk, kQuantities);
  f << "\n"
    << "# rel_* = (cell - ref)/ref of the bulk mean, se_* its standard error, z_* = diff/sqrt(se^2+se_ref^2);"
       " err = max |rel_*|; pareto: on the front of cpu_s_per_time against err (ref excluded)\n"
    << "# cost per unit time of flow (sqrt(length/g)), deposition excluded; wall times on a loaded shared machine\n"
    << "# dt tol wall_s_per_time cpu_s_per_time sweeps_per_step capped_fraction max_overlap_D max_shear_step"
       " sigma_p sigma_p_se rel_s se_s z_s gd_sqrtT gd_sqrtT_se rel_g se_g z_g nu nu_se rel_nu se_nu z_nu"
       " err err_se pareto is_ref\n";
}

void write_row(std::ostream& f, const Cell& c, bool on_front, bool is_ref) {
  if (!c.failed.empty()) {  // a row of NaN keeps the blocks aligned; the reason as a comment
    f << "# dt=" << c.dt << " tol=" << c.tol << " failed: " << c.failed << "\n" << c.dt << " " << c.tol;
    for (int k = 0; k < 25; ++k) f << " nan";
    f << "\n";
    return;
  }
  app::Row row;
  row.add("%g %g %.4g %.4g %.4g %.4g %.4g %.4g", c.dt, c.tol, c.wall_per_time, c.cpu_per_time, c.r.sweeps_mean,
          c.r.capped_fraction, c.r.max_overlap_over_D, c.r.max_shear_step);
  for (std::size_t q = 0; q < kQuantities.size(); ++q) row.add_quantity(c.r.bulk.at(kQuantities[q].key), c.dev[q]);
  row.add(" %.4g %.3g %d %d", c.worst.err, c.worst.err_se, int(on_front), int(is_ref));
  f << row.text << "\n";
}

// DIR/work_precision_incline.txt: the header and one row per cell.
void write_table(const std::string& out, const app::InclinePoint& pt, const app::PrecisionGrid& grid,
                 const std::vector<Cell>& cells, const Cell& ref, double cpu_start) {
  const auto front = app::pareto_front_of(
      cells, [&](const Cell& c) { return &c == &ref || !c.failed.empty(); },
      [](const Cell& c) { return c.cpu_per_time; }, [](const Cell& c) { return c.worst.err; });
  std::ofstream f = app::open_table(out);
  write_header(f, pt, grid, ref);
  app::write_blocks(f, cells, [&](std::size_t i, const Cell& c) { write_row(f, c, front[i], &c == &ref); });
  f << "\n\n# total CPU of the incline grid: " << process_cpu_seconds() - cpu_start << " s\n";
  app::check_written(f, out);
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("incline_precision", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    Options o;
    add_options(cli, o);
    cli.parse();
    app::finish_incline_options(common, o.pt);
    const double cpu_start = process_cpu_seconds();
    const auto grid = app::precision_grid(o.dt_list, "--dts", o.tol_list, "--tols");
    const std::string out = (app::prepare_output_dir(common.out, "bench") / "work_precision_incline.txt").string();

    std::vector<Cell> cells =
        app::run_grid(grid, [&](double dt, double tol) { return run_cell(o.pt, grid, common.quiet, dt, tol); });
    const Cell& ref = *std::find_if(cells.begin(), cells.end(),
                                    [&](const Cell& c) { return grid.is_ref(c.dt, c.tol); });
    compare(cells, ref);
    write_table(out, o.pt, grid, cells, ref, cpu_start);
    std::printf("incline_precision: %zu cells, results in %s; total CPU %.0f s\n", cells.size(), out.c_str(),
                process_cpu_seconds() - cpu_start);
    return 0;
  });
}
