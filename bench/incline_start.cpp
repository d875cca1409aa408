// What the start of an incline run costs and whether it matters: one angle
// run from its own deposition (at rest, as every sweep point is) and from
// the final state of a steady run at another angle on the same pile
// (continuation, the run in the point file --start), side by side on two
// threads. Prints per run the verdict, the time to the plateau, steps and
// CPU seconds; then each bulk value of both with its error and their
// difference in combined errors.
// The run from rest is cached like a sweep point (same key); the continued
// run is not. The start file is read whatever its key (another code
// version's point file will do: only its final grains are used).
//   incline_start --preset paper --theta 14 --start out/cache/<hash>.h5 --cache /tmp/cache
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "base/cpu_clock.hpp"
#include "base/error.hpp"
#include "cli/cli.hpp"
#include "store/incline_record.hpp"
#include "store/incline_sweep.hpp"
#include "store/point_cache.hpp"
#include "study/incline_options.hpp"
#include "study/presets.hpp"
#include "study/study.hpp"

using namespace cdrheo;

namespace {

struct Timed {
  app::InclineResult r;
  double cpu = 0;
};

void print_run(const char* what, const Timed& t) {
  const app::InclineResult& r = t.r;
  std::printf("# %s: %s, t_steady %.1f, %lld steps after the tilt, %.1f s CPU%s\n", what, app::to_string(r.status),
              r.t_steady, static_cast<long long>(r.steps), t.cpu, r.from_cache ? " (read from the cache)" : "");
}

// The run from rest (cached) on a second thread beside the continued one;
// an error in either is rethrown here after both ended.
void run_both(const app::InclinePoint& pt, const app::InclinePoint& cont_pt, const app::InclineStart& from_state,
              const std::string& cache, Timed& rest, Timed& cont) {
  std::exception_ptr rest_failed;
  std::thread a([&] {
    try {
      const double c0 = thread_cpu_seconds();
      rest.r = app::run_or_load_incline_result(pt, cache, true);
      rest.cpu = thread_cpu_seconds() - c0;
    } catch (...) {
      rest_failed = std::current_exception();
    }
  });
  std::exception_ptr cont_failed;
  try {
    const double c0 = thread_cpu_seconds();
    cont.r = app::run_incline_point(cont_pt, "continued", true, &from_state);
    cont.cpu = thread_cpu_seconds() - c0;
  } catch (...) {
    cont_failed = std::current_exception();
  }
  a.join();
  for (const auto& e : {rest_failed, cont_failed})
    if (e) std::rethrow_exception(e);
}

}  // namespace

int main(int argc, char** argv) {
  return app::run_main("incline_start", argc, argv, [](app::Cli& cli) {
    auto& common = cli.common();
    double theta = 14.0;
    std::string cache = "out/cache", start_file;
    cli.add_range("--theta", theta, 0.0, 90.0, "angle of the two runs compared", "degrees", true, true);
    cli.add_string("--start", start_file, "incline point file of a steady run whose final state starts the continued run");
    cli.add_string("--cache", cache, "cache folder of the run from rest");
    std::string save;
    cli.add_string("--save", save, "write the continued run's point file here (its series show the approach)");
    double scale = 1.0;
    cli.add_positive("--scale-flow", scale,
                     "multiply every velocity and spin of the start by this (a start nearer a faster plateau)");
    double t_min = 0;
    bool t_min_given = false;
    cli.add_nonneg("--continued-t-min", t_min,
                   "the continued run's t_min (no plateau verdict before it); not given: the study's", "sqrt(length/g)");
    cli.on_given("--continued-t-min", [&t_min_given] { t_min_given = true; });
    cli.parse();
    app::InclinePoint base;
    app::apply_incline_preset(app::study_of(common), base);
    app::finish_incline_options(common, base);
    if (start_file.empty()) throw Error("--start FILE is required");
    app::InclinePoint pt = base;
    pt.incline.theta_deg = theta;
    app::InclinePoint cont_pt = pt;
    if (t_min_given) cont_pt.t_min = t_min;
    app::InclineResult start;
    {
      const std::lock_guard<std::mutex> lock(app::h5_mutex());
      start = app::load_incline_result(start_file, base);
    }
    if (start.status != app::FlowStatus::steady) throw Error("the start run in " + start_file + " is not steady: " + start.message);
    if (start.snapshot.size() == 0) throw Error(start_file + " holds no final configuration");
    app::InclineStart from_state{start.snapshot, start.pile};
    for (std::size_t k = 0; k < from_state.grains.size(); ++k) {
      from_state.grains.vx[k] *= scale;
      from_state.grains.vy[k] *= scale;
      from_state.grains.w[k] *= scale;
    }
    // Every input checked before the two runs start (an error inside a run
    // is carried out of its thread below, never a crash).
    app::check_incline_point(pt);
    app::check_incline_point(cont_pt);
    app::check_incline_start(cont_pt, from_state);

    Timed rest, cont;
    run_both(pt, cont_pt, from_state, cache, rest, cont);
    if (!save.empty()) {
      const std::lock_guard<std::mutex> lock(app::h5_mutex());
      app::save_incline_result(save, cont.r);
    }

    std::printf("# %s, theta = %g deg, mu = %g, H = %g <D>; continued from the final state of %s (velocities x %g): %s\n",
                app::study_of(common).name.c_str(), theta, base.incline.mu, base.pile.H_D, start_file.c_str(), scale,
                start.message.c_str());
    print_run("from rest", rest);
    print_run("continued", cont);
    std::printf("# quantity from_rest err continued err z\n");
    if (rest.r.status != app::FlowStatus::steady || cont.r.status != app::FlowStatus::steady) return 0;
    for (const std::string& q : app::incline_sweep_quantities()) {
      const auto& x = rest.r.bulk.at(q);
      const auto& y = cont.r.bulk.at(q);
      std::printf("%s %.6g %.2g %.6g %.2g %+.2f\n", q.c_str(), x.mean, x.error, y.mean, y.error,
                  (y.mean - x.mean) / std::hypot(x.error, y.error));
    }
    return 0;
  });
}
