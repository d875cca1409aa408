#include "figkit/incline_figure.hpp"

#include <chrono>

#include "study/incline_options.hpp"
#include "store/incline_record.hpp"
#include "store/point_cache.hpp"
#include "study/cache_option.hpp"

namespace cdrheo::app {

int run_steady_incline_figure(Cli& cli, const std::string& name, const std::string& figure_dir,
                              const std::function<void(const SteadyIncline&)>& draw) {
  auto& common = cli.common();
  InclinePoint pt;
  add_incline_options(cli, pt);
  std::string cache_dir = kDefaultCacheDir;
  add_cache_option(cli, cache_dir);
  cli.parse();
  finish_incline_options(common, pt);
  const auto t0 = std::chrono::steady_clock::now();
  FigureOutput out(cli, name, describe_inputs(pt), figure_dir);
  // From the cache when another figure (or cache_points) ran this point.
  const InclineResult r = run_or_load_incline_result(pt, cache_dir, common.quiet);
  require_steady(r);
  draw({common, pt, r, out});
  return out.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

void golden_pile(FigureOutput& out, const InclineResult& r) {
  auto exact = [&](const char* key, double v, double rel, const char* why) {
    out.golden(key, v, rel, 0.0, std::string("exact, from the seeded generator (no dynamics): ") + why);
  };
  exact("n_mobile", static_cast<double>(r.pile.n_mobile), 0.0, "grain count from H, Lx and nu_fill");
  exact("n_fixed", static_cast<double>(r.pile.n_fixed), 0.0, "base grains: round(Lx / <D>)");
  exact("Lx", r.pile.Lx, 1e-14, "strip width Lx_D <D>, closed exactly by the last base grain");
  exact("column_height", r.pile.column_height, 1e-12, "insertion column: grain area / (0.3 Lx)");
  exact("insert_mean_y", r.pile.insert_mean_y, 1e-12, "mean height of the random insertion (seeded)");
}

}  // namespace cdrheo::app
