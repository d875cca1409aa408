#include "figkit/shear_figure.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "figkit/figure_output.hpp"
#include "figkit/shear_tables.hpp"
#include "store/shear_record.hpp"
#include "study/shear_options.hpp"
#include "io/table.hpp"

namespace cdrheo::app {

int run_single_shear_figure(Cli& cli, const SingleShearFigure& fig) {
  auto& common = cli.common();
  ShearPoint pt;
  pt.sample_every = fig.sample_every;
  add_shear_options(cli, pt);
  RunControl ctl;
  add_run_control_options(cli, ctl);
  cli.parse();
  finish_shear_options(common, pt);
  const auto t0 = std::chrono::steady_clock::now();
  char inputs[256];
  std::snprintf(inputs, sizeof inputs, "N=%zu nu=%g mu=%g gd=%g dstrain=%g tol=%g strain=%g window=[%g,%g]", pt.n,
                pt.nu, pt.shear.mu, pt.shear.gamma_dot, pt.shear.dstrain, pt.shear.tol, pt.strain, pt.avg_from,
                pt.strain);
  FigureOutput out(cli, fig.name, inputs, fig.figure_dir);

  ShearPointResult r;
  try {
    r = run_shear_point(pt, fig.name.substr(0, 5), common.quiet, ctl);
  } catch (const Stopped& s) {
    std::fprintf(stderr, "%s: %s\n", fig.name.c_str(), s.what());
    return 3;  // incomplete on purpose: resume with the same --checkpoint
  }
  io::H5Writer h5(out.file(fig.name + ".h5"));
  io::write_provenance(h5, out.provenance());
  write_shear_point(h5, "/", r);
  h5.commit();
  write_shear_table(out.file("series.dat"), r, out.header_lines());

  // Early values of the exact trajectory. Round-off amplification measured
  // by figure 4 (gd = 1e-2 vs 1e2) is below 1e-12 up to strain 0.05, so a
  // tolerance of 1e-9 has a margin of 1000.
  const io::Table t = io::read_table(out.file("series.dat"));
  const auto& strain = t.column("strain");
  for (const auto& col : fig.early_columns)
    for (double s : {0.01, 0.02, 0.05}) {
      const auto k = static_cast<std::size_t>(std::lower_bound(strain.begin(), strain.end(), s - 1e-12) - strain.begin());
      if (k >= strain.size()) continue;
      char key[96];
      std::snprintf(key, sizeof key, "%s_at_%g", col.c_str(), strain[k]);
      out.golden_exact(key, t.column(col)[k], 1e-9, "round-off only (< 1e-12 measured by fig04 up to strain 0.05)");
    }
  for (const auto& key : fig.steady_keys) out.golden_steady(key + "_mean", r.steady.at(key));
  out.plot_value("nu", pt.nu);
  out.plot_value("mu", pt.shear.mu);
  if (!common.quiet) std::fprintf(stderr, "%s\n", summarize(r).c_str());
  return out.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

}  // namespace cdrheo::app
