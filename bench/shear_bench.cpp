// Benchmark: wall seconds per unit strain of simple shear, with the solver
// diagnostics that explain it (sweeps per step, share of steps at the cap,
// largest overlap) and the steady values measured on the way.
// Usage: shear_bench [--N 2500] [--nu 0.8] [--mu 0] [--strain 2] [--avg-from 1]
//                    [--dstrain 1e-3] [--tol 1e-4] [--out DIR]
// Appends one line to DIR/shear_bench.txt (default bench/results).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sys/utsname.h>
#include <thread>

#include "cli/cli.hpp"
#include "cli/output_dir.hpp"
#include "study/shear_options.hpp"
#include "run/shear_point.hpp"
#include "base/error.hpp"
#include "io/provenance.hpp"

using namespace cdrheo;

namespace {

// The columns of the result line, in order (also the table header; bench/stress.sh
// asks for them with --print-columns, so its table cannot drift from this line).
constexpr const char* kColumns =
    "N nu mu gamma_dot dstrain tol relax threads wall_s_per_strain sweeps_per_step capped_fraction "
    "max_overlap_D mean_overlap_D energy_closure finite trusted "
    "p_gd2 p_gd2_err sigma_p sigma_p_err T_gd2 T_gd2_err cpu_s_per_strain contacts cpu_ns_per_update";

// 1 if every series value is finite (no NaN or infinity anywhere in the run).
int all_finite(const app::ShearPointResult& r) {
  for (const auto* c : r.series.columns())
    for (double v : *c)
      if (!std::isfinite(v)) return 0;
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("shear_bench", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    common.out = "bench/results";
    app::ShearPoint pt;
    pt.energy = false;  // what a production run pays for
    add_shear_options(cli, pt);
    cli.add_flag("--energy", pt.energy, "keep the energy ledger (closure column; costs two passes per step)");
    cli.on_preset([&pt](app::CommonOptions&) {
      pt.n = 2500;
      pt.strain = 2.0;
      pt.avg_from = 1.0;
    });
    bool print_columns = false;
    cli.add_flag("--print-columns", print_columns, "print the names of the result line's columns and exit");
    cli.parse();
    if (print_columns) {
      std::printf("%s\n", kColumns);
      return 0;
    }
    app::finish_shear_options(common, pt);
    const std::string out = (app::prepare_output_dir(common.out, "bench") / "shear_bench.txt").string();
    const auto r = app::run_shear_point(pt, "bench", common.quiet);
    const double wall_per_strain = r.wall_seconds / pt.strain;
    const double cpu_per_strain = r.cpu_seconds / pt.strain;
    // Mean solver pairs per step and CPU nanoseconds per contact update.
    double contacts = 0.0;
    for (double c : r.series.contacts) contacts += c;
    if (r.series.rows()) contacts /= static_cast<double>(r.series.rows());
    double sweeps_total = 0.0;
    for (double sw : r.series.sweeps_mean) sweeps_total += sw * pt.sample_every;
    const double ns_per_update = sweeps_total * contacts > 0 ? 1e9 * r.cpu_seconds / (sweeps_total * contacts) : 0.0;
    char line[1024];
    std::snprintf(line, sizeof line,
                  "%zu %.3f %.2f %g %g %g %g %u %.4f %.1f %.3g %.3g %.3g %.3g %d %d %.4g %.3g %.4g %.3g %.4g %.3g %.4f %.0f %.2f",
                  pt.n, pt.nu, pt.shear.mu, pt.shear.gamma_dot, pt.shear.dstrain, pt.shear.tol, pt.shear.relax,
                  pt.shear.threads, wall_per_strain, r.steady.at("sweeps").mean, r.capped_fraction,
                  r.max_overlap_over_D, r.mean_overlap_over_D, pt.energy ? r.energy_closure : 0.0, all_finite(r),
                  app::distrust_reason(r).empty() ? 1 : 0,
                  r.steady.at("p_over_gd2").mean, r.steady.at("p_over_gd2").error,
                  r.steady.at("sigma_over_p").mean, r.steady.at("sigma_over_p").error,
                  r.steady.at("T_over_gd2").mean, r.steady.at("T_over_gd2").error, cpu_per_strain, contacts,
                  ns_per_update);
    std::printf("%s\n", line);
    {
      const bool fresh = !std::ifstream(out).good();
      std::ofstream f(out, std::ios::app);
      if (!f) throw Error("cannot write benchmark result to '" + out + "'");
      if (fresh) {
        utsname u{};
        uname(&u);
        f << "# cdrheo shear benchmark, code " << io::code_version() << ", " << u.machine << " " << u.release << ", "
          << std::thread::hardware_concurrency() << " hardware threads\n"
          << "# " << kColumns << "\n";
      }
      f << line << "\n";
    }
    return 0;
  });
}
