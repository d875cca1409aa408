// Benchmark: the packing generator (scene/packing.hpp) alone, the set-up cost
// of every simple-shear point: wall and CPU seconds, projection iterations,
// their NLGS sweeps, the growth stages that needed the tight fallback
// projections, and the largest overlap left, one row per N.
// Usage: packing_bench [--Ns 2500,10000] [--nu 0.8] [--seed 1]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "base/cpu_clock.hpp"
#include "base/format.hpp"
#include "cli/cli.hpp"
#include "cli/number_list.hpp"
#include "core/material.hpp"
#include "scene/packing.hpp"

using namespace cdrheo;

int main(int argc, char** argv) {
  return app::run_main("packing_bench", argc, argv, [](app::Cli& cli) {
    std::string ns_text = "2500,10000";
    double nu = 0.8;
    long seed = 1;
    cli.add_string("--Ns", ns_text, "grain counts, comma-separated");
    cli.add_range("--nu", nu, 0.0, 0.9, "packing fraction", "dimensionless", true, true);
    cli.add_count("--seed", seed, 0, "random seed of the packings");
    cli.parse();
    const auto ns = app::parse_number_list(ns_text, "--Ns", 1, 1e8, "a grain count of at least 2");
    for (double n : ns)
      if (n != std::floor(n)) throw CLI::ValidationError("--Ns", "a grain count must be a whole number, got " + fmt(n));
    const Material mat;  // the paper's: <R> = 0.7, radii uniform within +-25%
    std::printf("# packing_bench: the packing generator alone, nu = %g, seed %ld\n", nu, seed);
    std::printf("# N nu wall_s cpu_s projections sweeps tight_stages max_overlap_D\n");
    for (double n_d : ns) {
      const auto n = static_cast<std::size_t>(n_d);
      const double cpu0 = thread_cpu_seconds();
      const auto t0 = std::chrono::steady_clock::now();
      const Packing p = make_packing(n, nu, mat, static_cast<std::uint64_t>(seed));
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double cpu = thread_cpu_seconds() - cpu0;
      std::printf("%zu %.3f %.3f %.3f %d %ld %d %.3g\n", n, nu, wall, cpu, p.projections, p.sweeps, p.tight_stages,
                  max_overlap(p.grains, p.cell) / (2 * mat.mean_radius));
      std::fflush(stdout);
    }
    return 0;
  });
}
