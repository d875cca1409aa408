#include "figkit/cross_geometry_figure.hpp"
#include "cli/not_drawn.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "base/error.hpp"
#include "figkit/angle_sweep_output.hpp"
#include "figkit/density_sweep_output.hpp"

namespace cdrheo::app {

void write_cross_geometry(FigureOutput& out, io::H5Writer& h5, const CrossGeometryRuns& r) {
  const auto hdr = out.header_lines();
  for (const FrictionRuns& f : r.frictions) {
    const std::string tag = friction_tag(f.mu);
    if (!f.shear.results.empty()) {
      write_sweep_h5(h5, "/shear_" + tag, f.shear);
      write_sweep_table(out.file("shear_" + tag + ".dat"), f.shear, hdr);
    }
    if (!f.incline.points.empty()) {
      write_incline_sweep_h5(h5, "/incline_" + tag, f.incline);
      write_incline_sweep_table(out.file("incline_" + tag + ".dat"), f.incline, hdr);
    }
  }
}

void golden_incline_sweep(FigureOutput& out, const InclineSweepOutcome& o, const std::string& tag,
                          const std::vector<std::string>& quantities) {
  for (const auto& p : o.points) {
    char key[96];
    std::snprintf(key, sizeof key, "incline_%s_theta%g_status", tag.c_str(), p.theta_deg);
    out.golden(key, p.failed.empty() ? static_cast<double>(static_cast<int>(p.status)) : -1.0, 0.0, 0.0,
               "flow status code (0 steady, 1 stopped, 3 accelerating, ...): exact, the preset's angles lie clearly "
               "inside or outside the steady range");
    if (!p.steady()) continue;
    for (const auto& q : quantities) {
      std::snprintf(key, sizeof key, "incline_%s_theta%g_%s", tag.c_str(), p.theta_deg, q.c_str());
      out.golden_steady(key, p.bulk.at(q), std::max<std::size_t>(1, p.replicas.size()));
    }
  }
}

int run_cross_geometry_figure(Cli& cli, const std::string& name, const std::string& figure_dir,
                              CrossGeometrySettings s, const std::function<void(CrossGeometrySettings&)>& after_parse,
                              const std::function<void(const CrossGeometryFigure&)>& analyse) {
  auto& common = cli.common();
  add_cross_geometry_options(cli, s);
  cli.parse();
  finish_cross_geometry_options(common, s);
  if (after_parse) after_parse(s);
  if (s.shear.frictions.empty() && s.incline.frictions.empty())
    throw NotDrawn("the study gives this figure no shear densities and no incline angles");
  const auto t0 = std::chrono::steady_clock::now();
  FigureOutput out(cli, name, describe_inputs(s), figure_dir);
  const CrossGeometryRuns r = run_cross_geometry(s);
  io::H5Writer h5(out.file(name + ".h5"));
  io::write_provenance(h5, out.provenance());
  write_cross_geometry(out, h5, r);
  analyse({common, s, r, out, h5});
  h5.commit();
  return out.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

}  // namespace cdrheo::app
