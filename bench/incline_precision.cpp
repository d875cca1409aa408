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
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "study/incline_options.hpp"
#include "run/incline_point.hpp"
#include "cli/number_list.hpp"
#include "cli/output_dir.hpp"
#include "base/cpu_clock.hpp"
#include "base/error.hpp"
#include "io/provenance.hpp"
#include "measure/work_precision.hpp"

using namespace cdrheo;

namespace {

const std::vector<std::string> kQuantities = {"sigma_over_p", "gd_over_sqrtT", "nu"};

struct Cell {
  double dt = 0, tol = 0;
  app::InclineResult r;
  double cpu_per_time = 0, wall_per_time = 0;
  std::vector<measure::Deviation> dev;
  measure::Worst worst;
  std::string failed;  // why the run gave no steady flow (e.g. the pile never came to rest)
};

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("incline_precision", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    common.out = "bench/results";
    app::InclinePoint pt;
    std::string dt_list = "2e-3,4e-3,8e-3", tol_list = "1e-2,1e-4,1e-6";
    add_incline_options(cli, pt);
    cli.add_string("--dts", dt_list, "comma-separated time steps of the grid");
    cli.add_string("--tols", tol_list, "comma-separated solver tolerances of the grid");
    cli.parse();
    app::finish_incline_options(common, pt);
    const double cpu_start = process_cpu_seconds();
    const auto grid = app::parse_grid(dt_list, "--dts", tol_list, "--tols");
    const auto& dts = grid.steps;
    const auto& tols = grid.tols;
    const double dt_ref = dts.front(), tol_ref = tols.back();
    const std::string out = (app::prepare_output_dir(common.out, "bench") / "work_precision_incline.txt").string();

    auto run_cell = [&](double dt, double tol) {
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
        c.r = app::run_incline_point(q, label, common.quiet);
        app::require_steady(c.r);
      } catch (const Error& e) {
        // A cell that fails is a result (too loose a tolerance may not even
        // settle the pile); only the reference must succeed.
        if (dt == dt_ref && tol == tol_ref) throw;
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
    };
    std::vector<Cell> cells;
    for (double tol : tols)
      for (double dt : dts) cells.push_back(run_cell(dt, tol));
    const Cell& ref = *std::find_if(cells.begin(), cells.end(),
                                    [&](const Cell& c) { return c.dt == dt_ref && c.tol == tol_ref; });
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (Cell& c : cells) {
      if (!c.failed.empty()) {
        c.dev.assign(kQuantities.size(), {nan, nan, nan});
        c.worst = {nan, nan, nan};
        continue;
      }
      for (const auto& name : kQuantities) c.dev.push_back(measure::deviation(c.r.bulk.at(name), ref.r.bulk.at(name)));
      c.worst = measure::worst_of(c.dev);
    }
    std::vector<double> cost, err;
    for (const Cell& c : cells) {
      const bool skip = &c == &ref || !c.failed.empty();
      cost.push_back(skip ? nan : c.cpu_per_time);
      err.push_back(skip ? nan : c.worst.err);
    }
    const auto front = measure::pareto_front(cost, err);

    std::ofstream f(out);
    if (!f) throw Error("cannot write '" + out + "'");
    f << "# cdrheo incline work-precision benchmark, code " << io::code_version() << "\n"
      << "# " << app::describe_inputs(pt) << "\n"
      << "# reference dt=" << dt_ref << " tol=" << tol_ref << ": sigma/p=" << ref.r.bulk.at("sigma_over_p").mean
      << "(" << ref.r.bulk.at("sigma_over_p").error << ") gd/sqrtT=" << ref.r.bulk.at("gd_over_sqrtT").mean << "("
      << ref.r.bulk.at("gd_over_sqrtT").error << ") nu=" << ref.r.bulk.at("nu").mean << "("
      << ref.r.bulk.at("nu").error << ")\n"
      << "# rel_* = (cell - ref)/ref of the bulk mean, se_* its standard error, z_* = diff/sqrt(se^2+se_ref^2);"
         " err = max |rel_*|; pareto: on the front of cpu_s_per_time against err (ref excluded)\n"
      << "# cost per unit time of flow (sqrt(length/g)), deposition excluded; wall times on a loaded shared machine\n"
      << "# dt tol wall_s_per_time cpu_s_per_time sweeps_per_step capped_fraction max_overlap_D max_shear_step"
         " sigma_p sigma_p_se rel_s se_s z_s gd_sqrtT gd_sqrtT_se rel_g se_g z_g nu nu_se rel_nu se_nu z_nu"
         " err err_se pareto is_ref\n";
    double last_tol = cells.front().tol;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const Cell& c = cells[i];
      if (c.tol != last_tol) f << "\n\n";
      last_tol = c.tol;
      if (!c.failed.empty()) {  // a row of NaN keeps the blocks aligned; the reason as a comment
        f << "# dt=" << c.dt << " tol=" << c.tol << " failed: " << c.failed << "\n" << c.dt << " " << c.tol;
        for (int k = 0; k < 25; ++k) f << " nan";
        f << "\n";
        continue;
      }
      char line[1024];
      int n = std::snprintf(line, sizeof line, "%g %g %.4g %.4g %.4g %.4g %.4g %.4g", c.dt, c.tol, c.wall_per_time,
                            c.cpu_per_time, c.r.sweeps_mean, c.r.capped_fraction, c.r.max_overlap_over_D,
                            c.r.max_shear_step);
      for (std::size_t q = 0; q < kQuantities.size(); ++q) {
        const auto& me = c.r.bulk.at(kQuantities[q]);
        n += std::snprintf(line + n, sizeof line - n, " %.5g %.3g %.4g %.3g %.3g", me.mean, me.error, c.dev[q].rel,
                           c.dev[q].rel_err, c.dev[q].z);
      }
      std::snprintf(line + n, sizeof line - n, " %.4g %.3g %d %d", c.worst.err, c.worst.err_se, int(front[i]), int(&c == &ref));
      f << line << "\n";
    }
    f << "\n\n# total CPU of the incline grid: " << process_cpu_seconds() - cpu_start << " s\n";
    if (!f) throw Error("failed writing '" + out + "'");
    std::printf("incline_precision: %zu cells, results in %s; total CPU %.0f s\n", cells.size(), out.c_str(),
                process_cpu_seconds() - cpu_start);
    return 0;
  });
}
