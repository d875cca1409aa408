// One point of a density sweep, for running a sweep as separate jobs (a
// cluster job array): computes the point into the cache folder, or does
// nothing if it is cached. The figure drivers, run afterwards with the same
// --preset and --cache, find every point there.
//   shear_sweep_point --preset paper --sweep mu0 --list          # number of points
//   shear_sweep_point --preset paper --sweep mu0 --index 3 --cache /shared/cdrheo-cache
#include <cstdio>

#include "cli/cli.hpp"
#include "store/shear_sweep.hpp"
#include "study/density_sweeps.hpp"
#include "base/error.hpp"

using namespace cdrheo;

int main(int argc, char** argv) {
  return app::run_main("shear_sweep_point", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    // Only the cache is written: no figure folder, no plot.
    for (const char* name : {"--out", "--no-plot"}) cli.remove(name);
    app::SweepSettings s;
    app::add_sweep_options(cli, s);
    std::string sweep = "mu0";
    long index = -1;
    bool list = false;
    cli.add_choice("--sweep", sweep, {"mu0", "mu0.4"}, "which density sweep");
    cli.add_count("--index", index, -1, "point to run, 0-based (see --list)");
    cli.add_flag("--list", list, "print the number of points and their packing fractions, run nothing");
    cli.parse();
    s.base.seed = common.seed;
    const auto pts = app::density_sweep(s, sweep == "mu0.4");
    if (list) {
      std::printf("%zu\n", pts.size());
      for (std::size_t k = 0; k < pts.size(); ++k) std::printf("# %zu nu=%.3f mu=%.2f\n", k, pts[k].nu, pts[k].shear.mu);
      return 0;
    }
    if (index < 0 || static_cast<std::size_t>(index) >= pts.size())
      throw Error("--index must be in [0, " + std::to_string(pts.size()) + ") for sweep " + sweep + " (see --list)");
    app::ShearPointResult r;
    const bool cached = app::run_or_load_point(pts[static_cast<std::size_t>(index)], s.cache_dir, common.quiet, r);
    std::fprintf(stderr, "%s: %s\n", cached ? "cached" : "computed", app::summarize(r).c_str());
    return 0;
  });
}
