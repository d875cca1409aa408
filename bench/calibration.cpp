// Calibration of the error bars against replicas (make calibration,
// docs/errors.md): every replica of every sweep point of a calibration
// study (studies/calibration/; density, pressure-controlled and angle sweeps), run (costliest first, over --threads) or
// read from the cache, and for each quantity the ratio of the replicas'
// scatter to the errors reported, for one run and for points of --group
// replicas, with each within-run error method of analysis/error_estimates.hpp:
// the pooled ratios in the table, every point's beside it (_points.txt),
// and every replica's mean and errors (.samples: the calibration can be
// redone from it without the cache).
//   calibration --study studies/calibration/quick.toml --group 3 --table bench/results/calibration_quick.txt
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <tuple>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "analysis/calibration.hpp"
#include "analysis/steady_series.hpp"
#include "base/error.hpp"
#include "base/format.hpp"
#include "cli/cli.hpp"
#include "io/progress.hpp"
#include "run/parallel_points.hpp"
#include "run/solver_trust.hpp"
#include "store/incline_record.hpp"
#include "store/replicas.hpp"
#include "store/shear_sweep.hpp"
#include "study/cross_geometry_sweeps.hpp"
#include "study/pressure_sweeps.hpp"
#include "study/presets.hpp"

using namespace cdrheo;

namespace {

// One replica to read: a shear or an incline point, and the sample (point)
// it belongs to; its quantities are named kind:quantity (shear, pressure, incline).
struct Task {
  bool incline = false;
  app::ShearPoint shear;
  app::InclinePoint slope;
  std::string point, kind;
};

std::vector<Task> tasks_of(const app::CrossGeometrySettings& s, const app::PressureSweepSettings& ps) {
  std::vector<Task> t;
  char name[96];
  for (const auto& f : s.incline.frictions)
    for (const app::InclinePoint& p : app::replica_tasks(app::angle_sweep(s.incline, f.mu), s.incline.replicas)) {
      std::snprintf(name, sizeof name, "incline:H=%g:theta=%g:mu=%g", p.pile.H_D, p.incline.theta_deg, p.incline.mu);
      t.push_back({true, {}, p, name, "incline"});
    }
  for (const auto& f : s.shear.frictions)
    for (const app::ShearPoint& p : app::replica_tasks(app::density_sweep(s.shear, f.mu), s.shear.replicas)) {
      std::snprintf(name, sizeof name, "shear:N=%zu:nu=%g:mu=%g", p.n, p.nu, p.shear.mu);
      t.push_back({false, p, {}, name, "shear"});
    }
  for (const auto& f : ps.frictions)
    for (const app::ShearPoint& p : app::replica_tasks(app::pressure_sweep(ps, f.mu), ps.replicas)) {
      std::snprintf(name, sizeof name, "pressure:N=%zu:I=%g:mu=%g", p.n, app::prescribed_inertial_number(p), p.shear.mu);
      t.push_back({false, p, {}, name, "pressure"});
    }
  return t;
}

// Incline replicas first, then the shear ones from the highest friction and
// density down (the costliest first, so that no core idles at the end).
std::vector<std::size_t> costliest_first(const std::vector<Task>& tasks) {
  std::vector<std::size_t> order(tasks.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto cost = [&](std::size_t k) {
    const Task& t = tasks[k];
    return t.incline ? std::make_tuple(1, 0.0, 0.0) : std::make_tuple(0, t.shear.shear.mu, t.shear.nu);
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
  return order;
}

// Per replica: the means and per-method errors of its quantities, or nothing
// (an incline flow that is not steady and trusted is no sample of the steady value).
struct Reading {
  bool usable = false;
  std::map<std::string, double> mean;
  std::map<std::string, std::map<app::ErrorMethod, double>> error;
};

Reading read(const Task& t, const std::string& cache) {
  Reading out;
  std::map<std::string, std::vector<double>> series;
  if (t.incline) {
    const app::InclineResult r = app::run_or_load_incline_result(t.slope, cache, true);
    if (r.status != app::FlowStatus::steady || !app::solver_distrust_reason(r.capped_fraction, r.max_overlap_over_D).empty())
      return out;
    series = app::incline_bulk_series(r);
    for (const auto& q : app::calibrated_incline_quantities()) out.mean["incline:" + q] = r.bulk.at(q).mean;
  } else {
    app::ShearPointResult r;
    app::run_or_load_point(t.shear, cache, true, r);
    if (!app::distrust_reason(r).empty()) return out;
    series = app::shear_steady_series(r);
    const bool pressure = pressure_controlled(t.shear.shear);
    for (const auto& q : pressure ? app::calibrated_pressure_quantities() : app::calibrated_shear_quantities())
      out.mean[t.kind + ":" + q] = r.steady.at(q).mean;
  }
  for (const auto& [q, x] : series)
    for (app::ErrorMethod m : app::error_methods()) out.error[t.kind + ":" + q][m] = app::error_estimate(m, x);
  out.usable = true;
  return out;
}

// The study's pressure-controlled sweeps (none unless it gives inertial
// numbers), with the seed and a --replicas given for the other sweeps.
app::PressureSweepSettings pressure_sweeps(const app::CommonOptions& common, const app::CrossGeometrySettings& s) {
  app::PressureSweepSettings ps;
  app::apply_pressure_sweep_preset(app::study_of(common), ps, "");
  ps.base.seed = common.seed;
  if (s.replicas_given) ps.replicas = s.shear.replicas;
  return ps;
}

std::string describe_pressure_sweeps(const app::PressureSweepSettings& ps) {
  if (ps.frictions.empty()) return "";
  return "; controlled: N=" + std::to_string(ps.base.n) + " strain=" + fmt("%g", ps.base.strain) +
         " avg_from=" + fmt("%g", ps.base.avg_from) + " " + app::pressure_sweep_text(ps) +
         " replicas=" + std::to_string(ps.replicas);
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("calibration", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    app::CrossGeometrySettings s;
    for (const char* name : {"--out", "--no-plot"}) cli.remove(name);
    app::add_cross_geometry_options(cli, s);
    int group = 3;
    std::string table;
    cli.add_count("--group", group, 2, "replicas per point of the grouped ratio (the figures' replicas)");
    cli.add_string("--table", table,
                   "output table of the pooled ratios, beside it <table>_points.txt with every point's "
                   "(default bench/results/calibration_<study>.txt)");
    cli.parse();
    app::finish_cross_geometry_options(common, s);
    const std::string study = app::study_of(common).name;
    const app::PressureSweepSettings ps = pressure_sweeps(common, s);
    if (table.empty()) table = "bench/results/calibration_" + study + ".txt";
    // Opened before the runs: an unwritable path fails at once.
    const std::string stem = table.substr(0, table.rfind(".txt"));
    std::ofstream out(table), points(stem + "_points.txt"), raw(stem + ".samples");
    if (!out || !points || !raw) throw Error("cannot write the tables '" + table + "' and " + stem + "_*.txt");

    // Refused before any run: the grouped ratio needs two groups per point.
    for (const int r : {s.shear.frictions.empty() ? 0 : s.shear.replicas, s.incline.frictions.empty() ? 0 : s.incline.replicas,
                        ps.frictions.empty() ? 0 : ps.replicas})
      if (r > 0 && r < 2 * group)
        throw Error("--group " + std::to_string(group) + " needs at least " + std::to_string(2 * group) +
                    " replicas per point, the study gives " + std::to_string(r) + " (--replicas)");
    const std::vector<Task> tasks = tasks_of(s, ps);
    const std::vector<std::size_t> order = costliest_first(tasks);
    std::vector<Reading> readings(tasks.size());
    std::vector<std::string> failed(tasks.size());
    std::size_t done = 0;
    const auto start = std::chrono::steady_clock::now();
    app::parallel_points(
        tasks.size(), s.incline.threads,
        [&](std::size_t k) { readings[order[k]] = read(tasks[order[k]], s.shear.cache_dir); },
        [&](std::size_t k, const std::string& why) {
          failed[order[k]] = why;
          if (common.quiet) return;
          const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          ++done;
          std::fprintf(stderr, "[calibration] %zu/%zu %s%s\n", done, tasks.size(), tasks[order[k]].point.c_str(),
                       app::eta_suffix(t, done, tasks.size()).c_str());
        });
    // One sample per point and quantity, over its usable replicas.
    std::vector<app::ReplicaSample> samples;
    std::vector<std::string> header = {"calibration of the error bars, study " + study + ": " + app::describe_inputs(s) +
                                       describe_pressure_sweeps(ps)};
    for (std::size_t k = 0; k < tasks.size();) {
      std::size_t end = k, usable = 0;
      std::map<std::string, app::ReplicaSample> by_q;
      for (; end < tasks.size() && tasks[end].point == tasks[k].point; ++end) {
        if (!failed[end].empty() || !readings[end].usable) continue;
        ++usable;
        for (const auto& [q, m] : readings[end].mean) {
          app::ReplicaSample& smp = by_q[q];
          smp.point = tasks[k].point;
          smp.quantity = q;
          smp.means.push_back(m);
          for (const auto& [method, e] : readings[end].error.at(q)) smp.errors[method].push_back(e);
        }
      }
      header.push_back(tasks[k].point + ": " + std::to_string(usable) + " of " + std::to_string(end - k) +
                       " replicas ran steady with trusted solves");
      for (auto& [q, smp] : by_q) samples.push_back(std::move(smp));
      k = end;
    }
    const app::Calibration c = app::calibrate(samples, group);
    raw << app::samples_table(samples, header);
    out << app::calibration_table(c, header, false);
    points << app::calibration_table(c, header, true);
    std::printf("%s", app::calibration_table(c, header, false).c_str());
    return 0;
  });
}
