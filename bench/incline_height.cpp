// Height independence of the incline bulk (paper: heights 25 to 100 <D>
// give the same bulk values): one angle and friction at two or more pile
// heights, same strip, time step and bulk margins; a table of every bulk
// value per height and, for each height after the first, its difference
// from the first in combined error bars. The points are cached like the
// angle sweeps'. `make incline-height` runs it (12 deg, mu = 0, H = 25, 50).
//   incline_height --theta 12 --mu 0 --heights 25,50 --table bench/results/incline_height.txt
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "study/angle_sweeps.hpp"
#include "cli/cli.hpp"
#include "store/incline_sweep.hpp"
#include "cli/number_list.hpp"
#include "base/error.hpp"

using namespace cdrheo;

namespace {

std::string errors_text(int replicas) {
  return replicas > 1 ? "errors combined over " + std::to_string(replicas) + " replicas per height"
                      : "block-averaging errors of one run each";
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("incline_height", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    app::InclineSweepSettings s;
    app::add_incline_sweep_options(cli, s);
    for (const char* n : {"--thetas-mu0", "--thetas-mu", "--mu-frictional"}) cli.remove(n);  // --theta, --mu here
    double theta = 12.0, mu = 0.0;
    std::string heights = "25,50", table = "bench/results/incline_height.txt";
    cli.add_range("--theta", theta, 0.0, 90.0, "incline angle", "degrees", true, true);
    cli.add_nonneg("--mu", mu, "friction coefficient", "dimensionless");
    cli.add_string("--heights", heights, "pile heights to compare, <D>, comma-separated (the first is the reference)");
    cli.add_string("--table", table, "output table");
    // Longer windows than the quick sweep: the comparison is the point here.
    cli.on_preset([&s](app::CommonOptions&) {
      s.base.t_avg = 200.0;
      s.base.t_max = 1500.0;
      s.base.bulk_margin_D = 8.0;
    });
    cli.parse();
    // Not finish_incline_sweep_options: the angle lists are not used here
    // (and --heights replaces --incline-H).
    s.base.seed = common.seed;
    s.threads = app::resolve_threads(common.threads);
    s.quiet = common.quiet;

    std::vector<app::InclinePoint> pts;
    for (double h : app::parse_number_list(heights, "--heights", 0, 1e6, "a pile height in <D>")) {
      app::InclinePoint p = s.base;
      p.pile.H_D = h;
      p.incline.theta_deg = theta;
      p.incline.mu = mu;
      app::check_incline_point(p);
      pts.push_back(p);
    }
    if (pts.size() < 2) throw Error("--heights: give at least two heights");
    std::ofstream out(table);  // opened before the runs: an unwritable path fails at once
    if (!out) throw Error("cannot write the table '" + table + "'");
    const app::InclineSweepOutcome o = app::run_incline_points(pts, {s.cache_dir, s.threads, s.quiet, "height"}, s.replicas);

    out << "# incline height independence: theta = " << theta << " deg, mu = " << mu << ", Lx = " << s.base.pile.Lx_D
        << " <D>, dt = " << s.base.incline.dt << ", t_avg = " << s.base.t_avg << ", bulk margin "
        << s.base.bulk_margin_D << " <D> from base and surface, seed " << s.base.seed << "\n";
    for (const auto& p : o.points)
      out << "# H = " << p.H_D << ": " << (p.failed.empty() ? app::to_string(p.status) : "failed") << ": " << p.message
          << "\n";
    out << "# z = (value(H) - value(H_ref)) / sqrt(err(H)^2 + err(H_ref)^2), " << errors_text(s.replicas) << "\n";
    out << "# quantity";
    for (const auto& p : o.points) out << "  H" << p.H_D << " err";
    for (std::size_t k = 1; k < o.points.size(); ++k) out << "  z_H" << o.points[k].H_D;
    out << "\n";
    const auto& ref = o.points.front();
    for (const auto& q : app::incline_sweep_quantities()) {
      char buf[64];
      out << q;
      for (const auto& p : o.points) {
        if (p.steady())
          std::snprintf(buf, sizeof buf, "  %.5g %.2g", p.bulk.at(q).mean, p.bulk.at(q).error);
        else
          std::snprintf(buf, sizeof buf, "  nan nan");
        out << buf;
      }
      for (std::size_t k = 1; k < o.points.size(); ++k) {
        const auto& p = o.points[k];
        double z = NAN;
        if (p.steady() && ref.steady()) {
          const auto &a = p.bulk.at(q), &b = ref.bulk.at(q);
          z = (a.mean - b.mean) / std::hypot(a.error, b.error);
        }
        std::snprintf(buf, sizeof buf, "  %+.2f", z);
        out << buf;
      }
      out << "\n";
    }
    out.close();
    std::fprintf(stderr, "wrote %s\n", table.c_str());
    for (const auto& p : o.points)
      if (!p.steady()) throw Error("H = " + std::to_string(p.H_D) + " <D> gave no steady flow: " + p.message);
    return 0;
  });
}
